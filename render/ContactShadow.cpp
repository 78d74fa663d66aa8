#include "render/ContactShadow.h"

#include <QOpenGLExtraFunctions>
#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

namespace twh::render {
namespace {

float heightAbove(float y, float radius, const ShadowCasters& casters) {
  return std::max(y - casters.floorHeight - radius, 0.0f);
}

float sigmaAt(float height, float radius, const ShadowCasters& casters) {
  return 0.5f * radius + 0.35f * height + 2.0f * casters.unit;
}

/// How far (scene units) beyond its axis a capsule's shadow shows: the Gaussian at three
/// sigma, plus its core. `height` picks the sigma: the lowest point's for the footprint,
/// the highest shadowing point's for the texels a capsule touches.
float shadowReach(float radius, float height, const ShadowCasters& casters) {
  return 0.6f * radius + 3.0f * sigmaAt(height, radius, casters);
}

std::size_t capsuleCount(const ShadowCasters& casters) {
  return std::min<std::size_t>(casters.starts.size(), ContactShadow::kMaxCapsules);
}

/// Multiplies into `open` one capsule's openness over the texels within its reach.
void shadeCapsule(std::vector<float>& open, glm::vec4 start, glm::vec4 end,
                  const ShadowCasters& casters, const ShadowSquare& square, int resolution) {
  const float radius = start.w;
  const glm::vec3 a(start), b(end);
  const float highest = std::min(heightAbove(std::max(a.y, b.y), radius, casters),
                                 ContactShadow::kNoShadowFromCentimetres * casters.unit);
  const float reach = shadowReach(radius, highest, casters);
  const float texel = 2.0f * square.halfSize / float(resolution);
  const glm::vec2 origin = glm::vec2(square.centre.x, square.centre.z) - square.halfSize;
  // Texel t's centre is at origin + (t + 0.5) * texel: the first at or past `offset`.
  const auto firstFrom = [&](float offset) {
    return std::clamp(int(std::ceil(offset / texel - 0.5f)), 0, resolution);
  };
  const glm::vec2 low = glm::min(glm::vec2(a.x, a.z), glm::vec2(b.x, b.z)) - reach - origin;
  const glm::vec2 high = glm::max(glm::vec2(a.x, a.z), glm::vec2(b.x, b.z)) + reach - origin;
  const int x0 = firstFrom(low.x), x1 = firstFrom(high.x);
  const int y0 = firstFrom(low.y), y1 = firstFrom(high.y);
  const glm::vec2 ab(b.x - a.x, b.z - a.z);
  const float abLength2 = std::max(glm::dot(ab, ab), 1e-6f);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const glm::vec2 p = origin + (glm::vec2(float(x), float(y)) + 0.5f) * texel;
      const float t = std::clamp(glm::dot(p - glm::vec2(a.x, a.z), ab) / abLength2, 0.0f, 1.0f);
      const float height = heightAbove(a.y + (b.y - a.y) * t, radius, casters);
      const float d =
          std::max(glm::length(p - (glm::vec2(a.x, a.z) + ab * t)) - 0.6f * radius, 0.0f);
      const float sigma = sigmaAt(height, radius, casters);
      const float strength = std::clamp(
          1.0f - height / (ContactShadow::kNoShadowFromCentimetres * casters.unit), 0.0f, 1.0f);
      open[std::size_t(y) * std::size_t(resolution) + std::size_t(x)] *=
          1.0f - 0.45f * strength * std::exp(-d * d / (2.0f * sigma * sigma));
    }
  }
}

} // namespace

ShadowSquare shadowSquare(const ShadowCasters& casters) {
  const std::size_t count = capsuleCount(casters);
  glm::vec2 low(1e30f), high(-1e30f);
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec4 start = casters.starts[i], end = casters.ends[i];
    const float lowest = heightAbove(std::min(start.y, end.y), start.w, casters);
    const float reach = shadowReach(start.w, lowest, casters);
    for (const glm::vec4& point : {start, end}) {
      low = glm::min(low, glm::vec2(point.x, point.z) - reach);
      high = glm::max(high, glm::vec2(point.x, point.z) + reach);
    }
  }
  if (count == 0) low = high = glm::vec2(0.0f);
  const glm::vec2 middle = 0.5f * (low + high);
  ShadowSquare square;
  square.centre = {middle.x, casters.floorHeight, middle.y};
  square.halfSize = std::max(0.5f * std::max(high.x - low.x, high.y - low.y), casters.unit);
  return square;
}

std::vector<std::uint8_t> shadowTexels(const ShadowCasters& casters, const ShadowSquare& square,
                                       int resolution) {
  const auto texels = std::size_t(resolution) * std::size_t(resolution);
  std::vector<float> open(texels, 1.0f);
  const std::size_t count = capsuleCount(casters);
  for (std::size_t i = 0; i < count; ++i)
    shadeCapsule(open, casters.starts[i], casters.ends[i], casters, square, resolution);
  // The floor is lit by mix(0.35, 1, open) in linear light; in sRGB that is the power
  // 1 / 2.2 of it (the power of a product is the product of the powers).
  std::vector<std::uint8_t> out(texels);
  for (std::size_t i = 0; i < texels; ++i)
    out[i] = std::uint8_t(std::lround(255.0f * std::pow(0.35f + 0.65f * open[i], 1.0f / 2.2f)));
  return out;
}

ContactShadow::ContactShadow() = default;
ContactShadow::~ContactShadow() = default;

Result<Done> ContactShadow::initialize(QOpenGLExtraFunctions& gl) {
  gl_ = &gl;
  gl_->glGenTextures(GLsizei(kTextures), textures_.data());
  const std::vector<std::uint8_t> lit(std::size_t(kResolution) * kResolution, 255);
  for (const unsigned texture : textures_) {
    gl_->glBindTexture(GL_TEXTURE_2D, texture);
    gl_->glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_->glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kResolution, kResolution, 0, GL_RED,
                      GL_UNSIGNED_BYTE, lit.data());
    gl_->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
  return Done{};
}

void ContactShadow::release() {
  if (!gl_) return;
  gl_->glDeleteTextures(GLsizei(kTextures), textures_.data());
  textures_.fill(0);
  drawn_.reset();
  gl_ = nullptr;
}

ShadowSquare ContactShadow::update(const ShadowCasters& casters) {
  if (drawn_ && *drawn_ == casters) return drawnSquare_;
  const ShadowSquare square = shadowSquare(casters);
  const std::vector<std::uint8_t> texels = shadowTexels(casters, square, kResolution);
  current_ = (current_ + 1) % kTextures;
  gl_->glBindTexture(GL_TEXTURE_2D, textures_[current_]);
  gl_->glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl_->glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kResolution, kResolution, GL_RED, GL_UNSIGNED_BYTE,
                       texels.data());
  gl_->glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
  drawn_ = casters;
  drawnSquare_ = square;
  return square;
}

} // namespace twh::render
