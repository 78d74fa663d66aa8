#version 330 core
// The contact shadow (render/ContactShadow's texture over the square uCentre.xz +-
// uHalfSize, drawn by floor.vert) darkening what is under it: blended as a factor of the
// colour already there, the floor's sRGB colour.
in vec3 vWorld;

uniform sampler2D uShadow;
uniform vec3 uCentre;
uniform float uHalfSize;

out vec4 fragColour;

void main() {
  float shade = texture(uShadow, (vWorld.xz - uCentre.xz) / (2.0 * uHalfSize) + 0.5).r;
  fragColour = vec4(vec3(shade), 1.0);
}
