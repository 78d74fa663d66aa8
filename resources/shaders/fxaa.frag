#version 330 core
// Fast approximate anti-aliasing (after Lottes' FXAA): where the luma of the four
// diagonal neighbours shows an edge, blends along the edge's direction; elsewhere
// passes the pixel through.
in vec2 vUv;

uniform sampler2D uImage;
uniform vec2 uTexel; // 1 / image size

out vec4 fragColour;

const vec3 kLuma = vec3(0.299, 0.587, 0.114);
const float kReduceMin = 1.0 / 128.0;
const float kReduceMul = 1.0 / 8.0;
const float kSpanMax = 8.0;
const float kEdgeThreshold = 1.0 / 16.0;

// A texel without filtering (cheaper on a software rasteriser), clamped to the image.
vec3 texel(ivec2 at) {
  return texelFetch(uImage, clamp(at, ivec2(0), textureSize(uImage, 0) - 1), 0).rgb;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 centre = texel(pixel);
  float lumaNW = dot(texel(pixel + ivec2(-1, -1)), kLuma);
  float lumaNE = dot(texel(pixel + ivec2(1, -1)), kLuma);
  float lumaSW = dot(texel(pixel + ivec2(-1, 1)), kLuma);
  float lumaSE = dot(texel(pixel + ivec2(1, 1)), kLuma);
  float lumaM = dot(centre, kLuma);
  float lumaMin = min(lumaM, min(min(lumaNW, lumaNE), min(lumaSW, lumaSE)));
  float lumaMax = max(lumaM, max(max(lumaNW, lumaNE), max(lumaSW, lumaSE)));
  if (lumaMax - lumaMin < kEdgeThreshold) {
    fragColour = vec4(centre, 1.0);
    return;
  }
  vec2 direction = vec2(-((lumaNW + lumaNE) - (lumaSW + lumaSE)),
                        (lumaNW + lumaSW) - (lumaNE + lumaSE));
  float reduce = max((lumaNW + lumaNE + lumaSW + lumaSE) * 0.25 * kReduceMul, kReduceMin);
  float scale = 1.0 / (min(abs(direction.x), abs(direction.y)) + reduce);
  direction = clamp(direction * scale, vec2(-kSpanMax), vec2(kSpanMax)) * uTexel;
  vec3 nearPair = 0.5 * (texture(uImage, vUv + direction * (1.0 / 3.0 - 0.5)).rgb +
                         texture(uImage, vUv + direction * (2.0 / 3.0 - 0.5)).rgb);
  vec3 farPair = nearPair * 0.5 + 0.25 * (texture(uImage, vUv - direction * 0.5).rgb +
                                          texture(uImage, vUv + direction * 0.5).rgb);
  float lumaFar = dot(farPair, kLuma);
  fragColour = vec4((lumaFar < lumaMin || lumaFar > lumaMax) ? nearPair : farPair, 1.0);
}
