#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

// Inputs and comparisons the model tests share.

namespace twh::test {

/// `count` draws of a standard normal distribution, the same for a seed.
inline std::vector<float> normalValues(std::size_t count, std::uint32_t seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> normal;
  std::vector<float> out(count);
  for (float& v : out)
    v = normal(random);
  return out;
}

/// The largest absolute difference of two vectors of one size.
inline double largestDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double largest = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    largest = std::max(largest, double(std::fabs(a[i] - b[i])));
  return largest;
}

} // namespace twh::test
