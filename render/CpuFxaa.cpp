#include "render/CpuFxaa.h"

#include <algorithm>
#include <cmath>

namespace twh::render {
namespace {

// fxaa.frag's constants, luma on 0..255 bytes.
constexpr float kLumaR = 0.299f / 255.0f, kLumaG = 0.587f / 255.0f, kLumaB = 0.114f / 255.0f;
constexpr float kReduceMin = 1.0f / 128.0f;
constexpr float kReduceMul = 1.0f / 8.0f;
constexpr float kSpanMax = 8.0f;
constexpr float kEdgeThreshold = 1.0f / 16.0f;
/// The farthest the blend reads from its pixel: half the longest span, plus the bilinear
/// neighbour.
constexpr int kMargin = int(kSpanMax / 2) + 2;

struct Colour {
  float r = 0, g = 0, b = 0;
  Colour operator+(Colour o) const { return {r + o.r, g + o.g, b + o.b}; }
  Colour operator*(float s) const { return {r * s, g * s, b * s}; }
  float luma() const { return r * kLumaR + g * kLumaG + b * kLumaB; }
};

/// The source rectangle (region and margin, clipped to the image) as bytes.
struct Source {
  const std::uint8_t* pixels;
  int x0, y0, width, height; ///< where it lies in the image, and its size
  int imageWidth, imageHeight;

  Colour texel(int x, int y) const {
    x = std::clamp(x, 0, imageWidth - 1) - x0;
    y = std::clamp(y, 0, imageHeight - 1) - y0;
    const std::uint8_t* p = pixels + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    return {float(p[0]), float(p[1]), float(p[2])};
  }
  /// Bilinear filtering as GL_LINEAR with clamp to edge does, at (x, y) in texel-centre
  /// coordinates.
  Colour sample(float x, float y) const {
    const float fx = std::floor(x), fy = std::floor(y);
    const int ix = int(fx), iy = int(fy);
    const float ax = x - fx, ay = y - fy;
    const Colour bottom = texel(ix, iy) * (1 - ax) + texel(ix + 1, iy) * ax;
    const Colour top = texel(ix, iy + 1) * (1 - ax) + texel(ix + 1, iy + 1) * ax;
    return bottom * (1 - ay) + top * ay;
  }
};

std::uint8_t toByte(float value) {
  return std::uint8_t(std::clamp(value + 0.5f, 0.0f, 255.0f));
}

} // namespace

void CpuFxaa::apply(QImage& image, std::span<const FxaaPass::Region> regions) {
  if (image.format() != QImage::Format_RGBX8888) return;
  for (const FxaaPass::Region& region : regions)
    applyRegion(image, region);
}

void CpuFxaa::applyRegion(QImage& image, const FxaaPass::Region& region) {
  const int width = image.width(), height = image.height();
  const int rx0 = std::max(region.x, 0), ry0 = std::max(region.y, 0);
  const int rx1 = std::min(region.x + region.width, width);
  const int ry1 = std::min(region.y + region.height, height);
  if (rx1 <= rx0 || ry1 <= ry0) return;
  const int sx0 = std::max(rx0 - kMargin, 0), sy0 = std::max(ry0 - kMargin, 0);
  const int sx1 = std::min(rx1 + kMargin, width), sy1 = std::min(ry1 + kMargin, height);
  const int sw = sx1 - sx0, sh = sy1 - sy0;
  source_.resize(std::size_t(sw) * std::size_t(sh) * 4);
  luma_.resize(std::size_t(sw) * std::size_t(sh));
  for (int y = 0; y < sh; ++y) {
    const std::uint8_t* row = image.constScanLine(sy0 + y) + std::size_t(sx0) * 4;
    std::uint8_t* copy = source_.data() + std::size_t(y) * std::size_t(sw) * 4;
    std::copy(row, row + std::size_t(sw) * 4, copy);
    float* luma = luma_.data() + std::size_t(y) * std::size_t(sw);
    for (int x = 0; x < sw; ++x)
      luma[x] = float(copy[4 * x]) * kLumaR + float(copy[4 * x + 1]) * kLumaG +
                float(copy[4 * x + 2]) * kLumaB;
  }
  const Source source{source_.data(), sx0, sy0, sw, sh, width, height};
  auto lumaAt = [&](int x, int y) {
    x = std::clamp(x, 0, width - 1) - sx0;
    y = std::clamp(y, 0, height - 1) - sy0;
    return luma_[std::size_t(y) * std::size_t(sw) + std::size_t(x)];
  };
  for (int y = ry0; y < ry1; ++y) {
    std::uint8_t* out = image.scanLine(y);
    for (int x = rx0; x < rx1; ++x) {
      const float lumaM = lumaAt(x, y);
      const float lumaNW = lumaAt(x - 1, y - 1), lumaNE = lumaAt(x + 1, y - 1);
      const float lumaSW = lumaAt(x - 1, y + 1), lumaSE = lumaAt(x + 1, y + 1);
      const float lumaMin = std::min({lumaM, lumaNW, lumaNE, lumaSW, lumaSE});
      const float lumaMax = std::max({lumaM, lumaNW, lumaNE, lumaSW, lumaSE});
      if (lumaMax - lumaMin < kEdgeThreshold) continue; // the pixel stays as drawn
      float dx = -((lumaNW + lumaNE) - (lumaSW + lumaSE));
      float dy = (lumaNW + lumaSW) - (lumaNE + lumaSE);
      const float reduce =
          std::max((lumaNW + lumaNE + lumaSW + lumaSE) * 0.25f * kReduceMul, kReduceMin);
      const float scale = 1.0f / (std::min(std::abs(dx), std::abs(dy)) + reduce);
      dx = std::clamp(dx * scale, -kSpanMax, kSpanMax);
      dy = std::clamp(dy * scale, -kSpanMax, kSpanMax);
      auto at = [&](float t) { return source.sample(float(x) + dx * t, float(y) + dy * t); };
      const Colour nearPair = (at(1.0f / 3.0f - 0.5f) + at(2.0f / 3.0f - 0.5f)) * 0.5f;
      const Colour farPair = nearPair * 0.5f + (at(-0.5f) + at(0.5f)) * 0.25f;
      const float lumaFar = farPair.luma();
      const Colour result = (lumaFar < lumaMin || lumaFar > lumaMax) ? nearPair : farPair;
      std::uint8_t* pixel = out + std::size_t(x) * 4;
      pixel[0] = toByte(result.r);
      pixel[1] = toByte(result.g);
      pixel[2] = toByte(result.b);
    }
  }
}

} // namespace twh::render
