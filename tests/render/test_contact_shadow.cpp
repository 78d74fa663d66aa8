#include "render/ContactShadow.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

using namespace twh::render;

namespace {

constexpr int kResolution = ContactShadow::kResolution;

/// A capsule from `a` to `b` (centimetres, floor at 0) of `radius`.
void addCapsule(ShadowCasters& casters, glm::vec3 a, glm::vec3 b, float radius) {
  casters.starts.emplace_back(a, radius);
  casters.ends.emplace_back(b, 0.0f);
}

/// A foot: a capsule lying 2 cm above the floor along z.
ShadowCasters foot() {
  ShadowCasters casters;
  addCapsule(casters, {0.0f, 6.0f, -10.0f}, {0.0f, 6.0f, 12.0f}, 4.0f);
  return casters;
}

std::uint8_t texelAt(const std::vector<std::uint8_t>& texels, int x, int y) {
  return texels[std::size_t(y) * kResolution + std::size_t(x)];
}

/// The texel whose centre is nearest the floor point (x, z).
glm::ivec2 texelOf(const ShadowSquare& square, float x, float z) {
  const float size = 2.0f * square.halfSize / float(kResolution);
  return {std::clamp(int((x - square.centre.x + square.halfSize) / size), 0, kResolution - 1),
          std::clamp(int((z - square.centre.z + square.halfSize) / size), 0, kResolution - 1)};
}

/// The shadow as the doc comment of shadowTexels defines it, every capsule evaluated at
/// every texel (no window): what the windowed computation must match.
std::vector<std::uint8_t> everyTexelEveryCapsule(const ShadowCasters& casters,
                                                 const ShadowSquare& square) {
  std::vector<std::uint8_t> out;
  const float size = 2.0f * square.halfSize / float(kResolution);
  for (int y = 0; y < kResolution; ++y)
    for (int x = 0; x < kResolution; ++x) {
      const glm::vec2 p(square.centre.x - square.halfSize + (float(x) + 0.5f) * size,
                        square.centre.z - square.halfSize + (float(y) + 0.5f) * size);
      double open = 1.0;
      for (std::size_t i = 0; i < casters.starts.size(); ++i) {
        const glm::vec3 a(casters.starts[i]), b(casters.ends[i]);
        const float radius = casters.starts[i].w;
        const glm::vec2 a2(a.x, a.z), ab(b.x - a.x, b.z - a.z);
        const float t =
            std::clamp(glm::dot(p - a2, ab) / std::max(glm::dot(ab, ab), 1e-6f), 0.0f, 1.0f);
        const float height = std::max(a.y + (b.y - a.y) * t - radius, 0.0f);
        const float d = std::max(glm::length(p - (a2 + ab * t)) - 0.6f * radius, 0.0f);
        const float sigma = 0.5f * radius + 0.35f * height + 2.0f;
        const float strength = std::clamp(1.0f - height / 90.0f, 0.0f, 1.0f);
        open *= 1.0 - 0.45 * strength * std::exp(-d * d / (2.0 * sigma * sigma));
      }
      out.push_back(std::uint8_t(std::lround(255.0 * std::pow(0.35 + 0.65 * open, 1.0 / 2.2))));
    }
  return out;
}

} // namespace

TEST_CASE("a low capsule darkens the floor under it and nowhere far from it") {
  const ShadowCasters casters = foot();
  const ShadowSquare square = shadowSquare(casters);
  // The square covers the foot and its soft edge, centred on it.
  CHECK(square.centre.x == Approx(0.0f).margin(1e-4));
  CHECK(square.centre.z == Approx(1.0f).margin(1e-4));
  CHECK(square.halfSize > 12.0f);
  const std::vector<std::uint8_t> texels = shadowTexels(casters, square, kResolution);
  REQUIRE(texels.size() == std::size_t(kResolution * kResolution));
  const glm::ivec2 under = texelOf(square, 0.0f, 0.0f);
  // 2 cm above the floor: open 0.56, lit mix(0.35, 1, 0.56) = 0.71, in sRGB 0.86 = 219.
  CHECK(texelAt(texels, under.x, under.y) == Approx(219).margin(2));
  CHECK(texelAt(texels, 0, 0) == 255);
  CHECK(texelAt(texels, kResolution - 1, kResolution - 1) == 255);
  // Lighter and lighter away from the foot's axis.
  for (int x = under.x; x + 1 < kResolution; ++x)
    CHECK(texelAt(texels, x, under.y) <= texelAt(texels, x + 1, under.y));
}

TEST_CASE("capsules from 90 cm up cast no shadow and two low ones darken more than one") {
  const ShadowCasters one = foot();
  const ShadowSquare square = shadowSquare(one);
  const std::vector<std::uint8_t> alone = shadowTexels(one, square, kResolution);

  ShadowCasters withHand = one;
  addCapsule(withHand, {0.0f, 95.0f, -10.0f}, {0.0f, 100.0f, 10.0f}, 5.0f);
  CHECK(shadowTexels(withHand, square, kResolution) == alone);

  ShadowCasters two = one;
  addCapsule(two, {-5.0f, 6.0f, 0.0f}, {5.0f, 6.0f, 0.0f}, 4.0f);
  const std::vector<std::uint8_t> both = shadowTexels(two, square, kResolution);
  const glm::ivec2 under = texelOf(square, 0.0f, 0.0f);
  CHECK(texelAt(both, under.x, under.y) < texelAt(alone, under.x, under.y));
  for (std::size_t i = 0; i < both.size(); ++i)
    REQUIRE(both[i] <= alone[i]);
}

TEST_CASE("each capsule's window of texels leaves the shadow as every texel would have it") {
  ShadowCasters casters;
  // Two feet, a shin rising from one of them, a hand hanging low, a tilted thigh.
  addCapsule(casters, {-12.0f, 5.0f, -8.0f}, {-12.0f, 5.0f, 14.0f}, 4.0f);
  addCapsule(casters, {12.0f, 5.0f, -6.0f}, {14.0f, 6.0f, 15.0f}, 4.0f);
  addCapsule(casters, {-12.0f, 9.0f, -8.0f}, {-11.0f, 48.0f, -6.0f}, 5.5f);
  addCapsule(casters, {30.0f, 70.0f, 4.0f}, {33.0f, 62.0f, 9.0f}, 3.0f);
  addCapsule(casters, {11.0f, 50.0f, -5.0f}, {9.0f, 88.0f, 2.0f}, 8.0f);
  const ShadowSquare square = shadowSquare(casters);
  const std::vector<std::uint8_t> windowed = shadowTexels(casters, square, kResolution);
  const std::vector<std::uint8_t> reference = everyTexelEveryCapsule(casters, square);
  REQUIRE(windowed.size() == reference.size());
  int worst = 0, shadowed = 0;
  for (std::size_t i = 0; i < windowed.size(); ++i) {
    worst = std::max(worst, std::abs(int(windowed[i]) - int(reference[i])));
    shadowed += reference[i] < 250;
  }
  CHECK(shadowed > 200);
  // Beyond three sigma a capsule's factor is within 0.5% of 1: one 8-bit level at most.
  CHECK(worst <= 1);
}
