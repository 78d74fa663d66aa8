#version 330 core
// A square of the floor plane around uCentre, from gl_VertexID (a 4-vertex strip).
uniform mat4 uViewProjection;
uniform vec3 uCentre;
uniform float uHalfSize;

out vec3 vWorld;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  vWorld = uCentre + vec3(corner.x, 0.0, corner.y) * uHalfSize;
  gl_Position = uViewProjection * vec4(vWorld, 1.0);
}
