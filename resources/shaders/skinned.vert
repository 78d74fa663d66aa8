#version 330 core
// Linear-blend skinning: each vertex follows up to four bones of the Bones block.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in uvec4 aBones;
layout(location = 3) in vec4 aWeights;

layout(std140) uniform Bones {
  mat4 uSkin[256];
};
uniform mat4 uViewProjection;
uniform float uInflate; // pushes the surface out along its normal (ghost shells)

out vec3 vWorld;
out vec3 vNormal;

void main() {
  mat4 skin = aWeights.x * uSkin[aBones.x] + aWeights.y * uSkin[aBones.y] +
              aWeights.z * uSkin[aBones.z] + aWeights.w * uSkin[aBones.w];
  vec3 normal = normalize(mat3(skin) * aNormal);
  vec3 world = (skin * vec4(aPosition, 1.0)).xyz + normal * uInflate;
  vWorld = world;
  vNormal = normal;
  gl_Position = uViewProjection * vec4(world, 1.0);
}
