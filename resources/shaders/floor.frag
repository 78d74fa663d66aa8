#version 330 core
// The floor: a light grey plane with a metre grid, darkened by the soft contact shadow of
// the shadow texture (computed by render/ContactShadow over the square uShadowCentre.xz +-
// uShadowHalfSize; no shadow outside it), and a fade into the background at its edge.
// Colours are sRGB throughout: no per-pixel gamma.
in vec3 vWorld;

uniform sampler2D uShadow;
uniform vec3 uShadowCentre;
uniform float uShadowHalfSize;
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
  vec2 shadowUv = (p - uShadowCentre.xz) / (2.0 * uShadowHalfSize) + 0.5;
  bool inside = all(greaterThanEqual(shadowUv, vec2(0.0))) && all(lessThanEqual(shadowUv, vec2(1.0)));
  float shade = inside ? texture(uShadow, shadowUv).r : 1.0;
  float grid = max(gridLine(p, 100.0 * uUnit, 0.8 * uUnit), 0.4 * gridLine(p, 25.0 * uUnit, 0.5 * uUnit));
  vec3 colour = mix(uFloorColour, uLineColour, grid) * shade;
  float edge = length(p - uCentre.xz) / uHalfSize;
  float alpha = 1.0 - smoothstep(0.45, 1.0, edge);
  fragColour = vec4(colour, alpha);
}
