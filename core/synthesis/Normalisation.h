#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace twh {

/// Mean and standard deviation of each dimension of a frame vector, computed on the
/// training takes and stored with the model. A dimension whose deviation is below kMinStd
/// (a joint that never moves) gets std 1, so it is centred but not blown up.
struct Normalisation {
  static constexpr double kMinStd = 1e-4;
  std::vector<float> mean;
  std::vector<float> std;

  std::size_t dim() const { return mean.size(); }
  /// In place: x = (x - mean) / std over rows of dim() values (data.size() a multiple).
  void normalise(std::span<float> data) const;
  /// In place: x = x * std + mean over rows of `stride` values, of which the first dim()
  /// are transformed (stride >= dim()).
  void denormalise(std::span<float> data, std::size_t stride) const;
};

/// Streaming accumulator of Normalisation over any number of frames (double sums).
class NormalisationBuilder {
public:
  explicit NormalisationBuilder(std::size_t dim) : sum_(dim, 0.0), squares_(dim, 0.0) {}
  /// Adds rows of dim values (data.size() a multiple of dim).
  void add(std::span<const float> data);
  std::size_t count() const { return count_; }
  /// Mean 0 and std 1 for every dimension when nothing was added.
  Normalisation build() const;

private:
  std::vector<double> sum_;
  std::vector<double> squares_;
  std::size_t count_ = 0;
};

} // namespace twh
