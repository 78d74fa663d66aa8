#include "render/CpuFxaa.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace twh::render {
namespace {

// FXAA's constants, luma on 0..255 bytes.
constexpr float kLumaR = 0.299f / 255.0f, kLumaG = 0.587f / 255.0f, kLumaB = 0.114f / 255.0f;
constexpr float kReduceMin = 1.0f / 128.0f;
constexpr float kReduceMul = 1.0f / 8.0f;
constexpr float kSpanMax = 8.0f;
constexpr float kEdgeThreshold = 1.0f / 16.0f;
/// The farthest the blend reads from its pixel: half the longest span, plus the bilinear
/// neighbour and one to spare.
constexpr int kMargin = int(kSpanMax / 2) + 2;

struct Colour {
  float r = 0, g = 0, b = 0;
  Colour operator+(Colour o) const { return {r + o.r, g + o.g, b + o.b}; }
  Colour operator*(float s) const { return {r * s, g * s, b * s}; }
  float luma() const { return r * kLumaR + g * kLumaG + b * kLumaB; }
};

/// The region and a margin of kMargin pixels around it, copied with clamp-to-edge (as a
/// texture sampled with GL_CLAMP_TO_EDGE), so that no read needs a bounds check.
struct Padded {
  const std::uint8_t* pixels;
  int width; ///< of a row, margins included

  /// Bilinear filtering (GL_LINEAR) at (x, y) in texel-centre coordinates of the padded
  /// copy; both are at least 0 within the margin.
  Colour sample(float x, float y) const {
    const int ix = int(x), iy = int(y);
    const float ax = x - float(ix), ay = y - float(iy);
    const std::uint8_t* p = pixels + (std::size_t(iy) * std::size_t(width) + std::size_t(ix)) * 4;
    const std::uint8_t* q = p + std::size_t(width) * 4;
    const float w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay), w01 = (1 - ax) * ay, w11 = ax * ay;
    auto mix = [&](int c) {
      return float(p[c]) * w00 + float(p[4 + c]) * w10 + float(q[c]) * w01 + float(q[4 + c]) * w11;
    };
    return {mix(0), mix(1), mix(2)};
  }
};

std::uint8_t toByte(float value) {
  return std::uint8_t(std::clamp(value + 0.5f, 0.0f, 255.0f));
}

} // namespace

void CpuFxaa::apply(QImage& image, std::span<const FxaaRegion> regions) {
  if (image.format() != QImage::Format_RGBX8888) return;
  // Every region is copied before any is smoothed: regions of neighbouring panes lie
  // within each other's reach, and each must read the picture as drawn.
  copies_.resize(regions.size());
  for (std::size_t i = 0; i < regions.size(); ++i)
    copyRegion(image, regions[i], copies_[i]);
  for (std::size_t i = 0; i < regions.size(); ++i)
    smoothRegion(image, copies_[i]);
}

void CpuFxaa::copyRegion(const QImage& image, const FxaaRegion& region, Copy& out) {
  const int width = image.width(), height = image.height();
  out.x = std::max(region.x, 0), out.y = std::max(region.y, 0);
  out.width = std::max(std::min(region.x + region.width, width) - out.x, 0);
  out.height = std::max(std::min(region.y + region.height, height) - out.y, 0);
  if (out.width == 0 || out.height == 0) return;
  const int pw = out.width + 2 * kMargin, ph = out.height + 2 * kMargin;
  out.pixels.resize(std::size_t(pw) * std::size_t(ph) * 4);
  out.luma.resize(std::size_t(pw) * std::size_t(ph));
  // Image columns and rows clamped to the image, as GL_CLAMP_TO_EDGE samples a texture.
  const int copyFrom = std::max(out.x - kMargin, 0);
  const int copyTo = std::min(out.x + out.width + kMargin, width);
  const int left = copyFrom - (out.x - kMargin); // padded columns left of the image
  for (int py = 0; py < ph; ++py) {
    const int y = std::clamp(out.y - kMargin + py, 0, height - 1);
    const auto* row = reinterpret_cast<const std::uint32_t*>(image.constScanLine(y));
    auto* copy = reinterpret_cast<std::uint32_t*>(out.pixels.data()) + std::size_t(py) * pw;
    std::fill(copy, copy + left, row[0]);
    std::memcpy(copy + left, row + copyFrom, std::size_t(copyTo - copyFrom) * 4);
    std::fill(copy + left + (copyTo - copyFrom), copy + pw, row[width - 1]);
    const std::uint8_t* bytes = out.pixels.data() + std::size_t(py) * std::size_t(pw) * 4;
    float* luma = out.luma.data() + std::size_t(py) * std::size_t(pw);
    for (int x = 0; x < pw; ++x)
      luma[x] = float(bytes[4 * x]) * kLumaR + float(bytes[4 * x + 1]) * kLumaG +
                float(bytes[4 * x + 2]) * kLumaB;
  }
}

void CpuFxaa::smoothRegion(QImage& image, const Copy& copy) {
  const int rx0 = copy.x, ry0 = copy.y, rw = copy.width, rh = copy.height;
  if (rw == 0 || rh == 0) return;
  const int pw = rw + 2 * kMargin;
  edges_.resize(std::size_t(rw));
  const Padded source{copy.pixels.data(), pw};
  for (int y = 0; y < rh; ++y) {
    // Rows of the padded luma: below (y - 1), this one, above (y + 1), from the first
    // column of the region.
    const float* below = copy.luma.data() + std::size_t(y + kMargin - 1) * pw + kMargin;
    const float* here = below + pw;
    const float* above = here + pw;
    std::uint8_t* edge = edges_.data();
    // The edge test of every pixel first: a loop the compiler vectorises.
    for (int x = 0; x < rw; ++x) {
      const float lumaMin = std::min(
          std::min(std::min(below[x - 1], below[x + 1]), std::min(above[x - 1], above[x + 1])),
          here[x]);
      const float lumaMax = std::max(
          std::max(std::max(below[x - 1], below[x + 1]), std::max(above[x - 1], above[x + 1])),
          here[x]);
      edge[x] = lumaMax - lumaMin >= kEdgeThreshold;
    }
    std::uint8_t* out = image.scanLine(ry0 + y) + std::size_t(rx0) * 4;
    for (int x = 0; x < rw; ++x) {
      if (!edge[x]) continue; // the pixel stays as drawn
      const float lumaNW = below[x - 1], lumaNE = below[x + 1];
      const float lumaSW = above[x - 1], lumaSE = above[x + 1];
      const float lumaMin = std::min({here[x], lumaNW, lumaNE, lumaSW, lumaSE});
      const float lumaMax = std::max({here[x], lumaNW, lumaNE, lumaSW, lumaSE});
      float dx = -((lumaNW + lumaNE) - (lumaSW + lumaSE));
      float dy = (lumaNW + lumaSW) - (lumaNE + lumaSE);
      const float reduce =
          std::max((lumaNW + lumaNE + lumaSW + lumaSE) * 0.25f * kReduceMul, kReduceMin);
      const float scale = 1.0f / (std::min(std::abs(dx), std::abs(dy)) + reduce);
      dx = std::clamp(dx * scale, -kSpanMax, kSpanMax);
      dy = std::clamp(dy * scale, -kSpanMax, kSpanMax);
      const float px = float(x + kMargin), py = float(y + kMargin);
      auto at = [&](float t) { return source.sample(px + dx * t, py + dy * t); };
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
