#version 330 core
// A square of the floor plane (uCentre.xz +- uHalfSize) covering the whole shadow texture,
// from gl_VertexID (a 4-vertex strip).
uniform vec3 uCentre;
uniform float uHalfSize;

out vec2 vFloor;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  vFloor = uCentre.xz + corner * uHalfSize;
  gl_Position = vec4(corner, 0.0, 1.0);
}
