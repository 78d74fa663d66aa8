#version 330 core
// The floor: a light grey plane with a metre grid, a soft contact shadow under the body
// pieces (capsules seen from above, softer and fainter the higher they are) and a fade
// into the background at its edge.
in vec3 vWorld;

const int kMaxCapsules = 96;
uniform int uCapsuleCount;
uniform vec4 uCapsuleA[kMaxCapsules]; // xyz end, w radius
uniform vec4 uCapsuleB[kMaxCapsules]; // xyz end
uniform vec3 uCentre;
uniform float uHalfSize;
uniform float uUnit;
uniform vec3 uFloorColour; // linear
uniform vec3 uLineColour;  // linear

out vec4 fragColour;

float gridLine(vec2 p, float spacing, float width) {
  vec2 cell = abs(fract(p / spacing + 0.5) - 0.5) * spacing;
  vec2 aa = fwidth(p);
  vec2 lines = 1.0 - smoothstep(vec2(width * 0.5), vec2(width * 0.5) + aa * 1.5, cell);
  return max(lines.x, lines.y);
}

void main() {
  vec2 p = vWorld.xz;
  float open = 1.0;
  for (int i = 0; i < uCapsuleCount; ++i) {
    vec3 a = uCapsuleA[i].xyz;
    vec3 b = uCapsuleB[i].xyz;
    float radius = uCapsuleA[i].w;
    vec2 ab = b.xz - a.xz;
    float t = clamp(dot(p - a.xz, ab) / max(dot(ab, ab), 1e-6), 0.0, 1.0);
    float height = max(mix(a.y, b.y, t) - vWorld.y - radius, 0.0);
    float d = max(length(p - (a.xz + ab * t)) - 0.6 * radius, 0.0);
    float sigma = 0.5 * radius + 0.35 * height + 2.0 * uUnit;
    float reach = clamp(1.0 - height / (90.0 * uUnit), 0.0, 1.0);
    open *= 1.0 - 0.45 * reach * exp(-d * d / (2.0 * sigma * sigma));
  }
  float grid = max(gridLine(p, 100.0 * uUnit, 0.8 * uUnit), 0.4 * gridLine(p, 25.0 * uUnit, 0.5 * uUnit));
  vec3 colour = mix(uFloorColour, uLineColour, grid) * mix(0.35, 1.0, open);
  float edge = length(p - uCentre.xz) / uHalfSize;
  float alpha = 1.0 - smoothstep(0.45, 1.0, edge);
  fragColour = vec4(pow(colour, vec3(1.0 / 2.2)), alpha);
}
