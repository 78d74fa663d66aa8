#include "core/synthesis/Normalisation.h"

#include <cmath>

namespace twh {

void Normalisation::normalise(std::span<float> data) const {
  const std::size_t d = dim();
  for (std::size_t i = 0; i < data.size(); ++i)
    data[i] = (data[i] - mean[i % d]) / std[i % d];
}

void Normalisation::denormalise(std::span<float> data, std::size_t stride) const {
  for (std::size_t row = 0; row + stride <= data.size(); row += stride)
    for (std::size_t i = 0; i < dim(); ++i)
      data[row + i] = data[row + i] * std[i] + mean[i];
}

void NormalisationBuilder::add(std::span<const float> data) {
  const std::size_t d = sum_.size();
  for (std::size_t row = 0; row + d <= data.size(); row += d) {
    for (std::size_t i = 0; i < d; ++i) {
      const double v = data[row + i];
      sum_[i] += v;
      squares_[i] += v * v;
    }
    ++count_;
  }
}

Normalisation NormalisationBuilder::build() const {
  Normalisation out;
  out.mean.assign(sum_.size(), 0.0f);
  out.std.assign(sum_.size(), 1.0f);
  if (count_ == 0) return out;
  for (std::size_t i = 0; i < sum_.size(); ++i) {
    const double mean = sum_[i] / double(count_);
    const double variance = std::max(0.0, squares_[i] / double(count_) - mean * mean);
    const double sd = std::sqrt(variance);
    out.mean[i] = float(mean);
    out.std[i] = sd < Normalisation::kMinStd ? 1.0f : float(sd);
  }
  return out;
}

} // namespace twh
