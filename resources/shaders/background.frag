#version 330 core
// A neutral vertical gradient.
in float vHeight;

uniform vec3 uTop;    // sRGB
uniform vec3 uBottom; // sRGB

out vec4 fragColour;

void main() {
  fragColour = vec4(mix(uBottom, uTop, clamp(vHeight, 0.0, 1.0)), 1.0);
}
