#version 330 core
// The floor's contact shadow at one point of the floor: how open the sky is under the
// body pieces (capsules seen from above, softer and fainter the higher they are), stored
// as the factor that darkens the floor's sRGB colour (1 = no shadow). Drawn into a small
// texture over the characters' footprint, once a frame.
in vec2 vFloor;

const int kMaxCapsules = 96;
uniform int uCapsuleCount;
uniform vec4 uCapsuleA[kMaxCapsules]; // xyz end, w radius
uniform vec4 uCapsuleB[kMaxCapsules]; // xyz end
uniform float uFloorHeight;
uniform float uUnit;

out vec4 fragColour;

void main() {
  vec2 p = vFloor;
  float open = 1.0;
  for (int i = 0; i < uCapsuleCount; ++i) {
    vec3 a = uCapsuleA[i].xyz;
    vec3 b = uCapsuleB[i].xyz;
    float radius = uCapsuleA[i].w;
    vec2 ab = b.xz - a.xz;
    float t = clamp(dot(p - a.xz, ab) / max(dot(ab, ab), 1e-6), 0.0, 1.0);
    float height = max(mix(a.y, b.y, t) - uFloorHeight - radius, 0.0);
    float d = max(length(p - (a.xz + ab * t)) - 0.6 * radius, 0.0);
    float sigma = 0.5 * radius + 0.35 * height + 2.0 * uUnit;
    float reach = clamp(1.0 - height / (90.0 * uUnit), 0.0, 1.0);
    open *= 1.0 - 0.45 * reach * exp(-d * d / (2.0 * sigma * sigma));
  }
  // The floor is lit by mix(0.35, 1, open) in linear light; in sRGB that is the power
  // 1 / 2.2 of it (the power of a product is the product of the powers).
  fragColour = vec4(pow(mix(0.35, 1.0, open), 1.0 / 2.2), 0.0, 0.0, 1.0);
}
