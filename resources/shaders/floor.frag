#version 330 core
// The floor: a light grey plane with a metre grid and a fade into the background at its
// edge (the contact shadow is drawn over it by shadow.frag). Colours are sRGB throughout:
// no per-pixel gamma.
in vec3 vWorld;

uniform vec3 uCentre;
uniform float uHalfSize;
uniform float uUnit;
uniform vec3 uFloorColour; // sRGB
uniform vec3 uLineColour;  // sRGB

out vec4 fragColour;

float gridLine(vec2 p, float spacing, float width) {
  vec2 cell = abs(fract(p / spacing + 0.5) - 0.5) * spacing;
  vec2 aa = fwidth(p);
  vec2 lines = 1.0 - smoothstep(vec2(width * 0.5), vec2(width * 0.5) + aa * 1.5, cell);
  return max(lines.x, lines.y);
}

void main() {
  vec2 p = vWorld.xz;
  float grid = max(gridLine(p, 100.0 * uUnit, 0.8 * uUnit), 0.4 * gridLine(p, 25.0 * uUnit, 0.5 * uUnit));
  vec3 colour = mix(uFloorColour, uLineColour, grid);
  float edge = length(p - uCentre.xz) / uHalfSize;
  float alpha = 1.0 - smoothstep(0.45, 1.0, edge);
  fragColour = vec4(colour, alpha);
}
