#include "app/studio/timeline/WaveformPyramid.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>
#include <vector>

using twh::studio::SampleRange;
using twh::studio::WaveformPyramid;

namespace {

SampleRange bruteForce(const std::vector<float>& samples, std::int64_t first, std::int64_t end) {
  SampleRange out;
  first = std::max<std::int64_t>(first, 0);
  end = std::min<std::int64_t>(end, std::int64_t(samples.size()));
  for (std::int64_t i = first; i < end; ++i)
    out.include(samples[i], samples[i]);
  return out;
}

} // namespace

TEST_CASE("pyramid min/max equals a brute-force scan for any span", "[waveform]") {
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.0f, 0.3f);
  for (std::size_t count : {0u, 5u, 16u, 17u, 1000u, 48000u + 13u}) {
    std::vector<float> samples(count);
    for (float& s : samples)
      s = noise(random);
    const WaveformPyramid pyramid(samples);
    CHECK(pyramid.sampleCount() == std::int64_t(count));
    std::uniform_int_distribution<std::int64_t> position(-20, std::int64_t(count) + 20);
    for (int trial = 0; trial < 400; ++trial) {
      std::int64_t a = position(random), b = position(random);
      if (a > b) std::swap(a, b);
      const SampleRange expected = bruteForce(samples, a, b);
      const SampleRange got = pyramid.range(a, b);
      REQUIRE(got.empty == expected.empty);
      if (!expected.empty) {
        REQUIRE(got.min == expected.min);
        REQUIRE(got.max == expected.max);
      }
    }
  }
}

TEST_CASE("pyramid finds a single spike at every zoom", "[waveform]") {
  std::vector<float> samples(1 << 16, 0.0f);
  samples[40000] = 0.9f;
  samples[40001] = -0.7f;
  const WaveformPyramid pyramid(samples);
  CHECK(pyramid.levelCount() == 13); // blocks of 16 .. 65536
  for (std::int64_t width : {1, 2, 3, 100, 4097, 65536}) {
    const std::int64_t first = std::max<std::int64_t>(0, 40000 - width / 2);
    const SampleRange range = pyramid.range(first, first + std::max<std::int64_t>(width, 2));
    CHECK(range.max == 0.9f);
  }
  CHECK(pyramid.range(0, 40000).max == 0.0f);
  CHECK(pyramid.range(40001, 40002).min == -0.7f);
  CHECK(pyramid.range(70000, 80000).empty);
}
