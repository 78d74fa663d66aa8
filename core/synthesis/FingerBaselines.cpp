#include "core/synthesis/FingerBaselines.h"

#include "core/motion/Rotation.h"

#include <algorithm>
#include <array>
#include <limits>
#include <span>

namespace twh {

namespace {

constexpr std::size_t kLanes = 16;
constexpr std::size_t kBlock = 8; ///< queries sharing one pass over the training rows

/// Dot product of two rows of `dim` (a multiple of kLanes) in kLanes independent sums,
/// which compilers vectorise.
float dot(const float* a, const float* b, std::size_t dim) {
  std::array<float, kLanes> lanes{};
  for (std::size_t d = 0; d < dim; d += kLanes)
    for (std::size_t l = 0; l < kLanes; ++l)
      lanes[l] += a[d + l] * b[d + l];
  float sum = 0.0f;
  for (float v : lanes)
    sum += v;
  return sum;
}

glm::dquat quatAt(const float* q) {
  return glm::dquat(q[0], q[1], q[2], q[3]);
}

} // namespace

FingerBaselines::FingerBaselines(std::size_t maxReferenceFrames, std::uint64_t seed)
    : maxReferenceFrames_(std::max<std::size_t>(maxReferenceFrames, 1)), sampler_(seed) {}

void FingerBaselines::store(std::size_t row, const TakeFrames& take, std::size_t f) {
  std::copy_n(take.inputs.data() + f * inputDim_, inputDim_, inputs_.data() + row * paddedDim_);
  std::copy_n(take.fingerQuats.data() + f * fingerJoints_ * 4, fingerJoints_ * 4,
              fingerQuats_.data() + row * fingerJoints_ * 4);
}

Result<Done> FingerBaselines::add(const TakeFrames& take) {
  if (!take.hasFingers) return Done{};
  if (mean_.empty()) {
    layout_ = take.layoutFingerprint;
    inputDim_ = take.inputDim;
    paddedDim_ = (inputDim_ + kLanes - 1) / kLanes * kLanes;
    fingerJoints_ = take.fingerJoints;
    mean_.assign(fingerJoints_, glm::dquat(0, 0, 0, 0));
  } else if (take.layoutFingerprint != layout_) {
    return Error{"", 0, "the baselines' takes have skeletons of different layouts"};
  }
  for (std::size_t f = 0; f < take.frames; ++f) {
    const float* quats = take.fingerQuats.data() + f * fingerJoints_ * 4;
    if (firstPose_.empty())
      for (std::size_t j = 0; j < fingerJoints_; ++j)
        firstPose_.push_back(quatAt(quats + j * 4));
    for (std::size_t j = 0; j < fingerJoints_; ++j)
      mean_[j] += alignHemisphere(quatAt(quats + j * 4), firstPose_[j]);
    // Reservoir sampling: every training frame seen so far is kept with the same chance.
    if (kept_ < maxReferenceFrames_) {
      inputs_.resize((kept_ + 1) * paddedDim_, 0.0f);
      fingerQuats_.resize((kept_ + 1) * fingerJoints_ * 4);
      store(kept_++, take, f);
    } else if (const std::uint64_t slot = sampler_() % (frames_ + 1); slot < kept_) {
      store(std::size_t(slot), take, f);
    }
    ++frames_;
  }
  return Done{};
}

void FingerBaselines::finish() {
  NormalisationBuilder builder(inputDim_);
  for (std::size_t f = 0; f < kept_; ++f)
    builder.add(std::span<const float>(inputs_.data() + f * paddedDim_, inputDim_));
  normalisation_ = builder.build();
  norms_.resize(kept_);
  for (std::size_t f = 0; f < kept_; ++f) {
    float* row = inputs_.data() + f * paddedDim_;
    normalisation_.normalise(std::span<float>(row, inputDim_));
    norms_[f] = dot(row, row, paddedDim_);
  }
  for (glm::dquat& q : mean_)
    q = glm::length(q) > 1e-12 ? glm::normalize(q) : glm::dquat(1, 0, 0, 0);
}

std::vector<glm::dquat> FingerBaselines::meanPose(std::size_t frames) const {
  std::vector<glm::dquat> out;
  out.reserve(frames * fingerJoints_);
  for (std::size_t f = 0; f < frames; ++f)
    out.insert(out.end(), mean_.begin(), mean_.end());
  return out;
}

std::vector<glm::dquat> FingerBaselines::nearestNeighbour(const TakeFrames& take) const {
  std::vector<glm::dquat> out(take.frames * fingerJoints_, glm::dquat(1, 0, 0, 0));
  std::vector<float> queries(kBlock * paddedDim_);
  for (std::size_t first = 0; first < take.frames; first += kBlock) {
    const std::size_t count = std::min(kBlock, take.frames - first);
    std::fill(queries.begin(), queries.end(), 0.0f);
    for (std::size_t q = 0; q < count; ++q) {
      float* row = queries.data() + q * paddedDim_;
      std::copy_n(take.inputs.data() + (first + q) * inputDim_, inputDim_, row);
      normalisation_.normalise(std::span<float>(row, inputDim_));
    }
    // |x - q|^2 = |x|^2 - 2 x.q + |q|^2; the last term does not change the argmin.
    std::array<float, kBlock> best;
    best.fill(std::numeric_limits<float>::infinity());
    std::array<std::size_t, kBlock> nearest{};
    for (std::size_t t = 0; t < kept_; ++t) {
      const float* row = inputs_.data() + t * paddedDim_;
      for (std::size_t q = 0; q < count; ++q) {
        const float distance = norms_[t] - 2.0f * dot(row, &queries[q * paddedDim_], paddedDim_);
        if (distance < best[q]) best[q] = distance, nearest[q] = t;
      }
    }
    for (std::size_t q = 0; q < count; ++q)
      for (std::size_t j = 0; j < fingerJoints_; ++j)
        out[(first + q) * fingerJoints_ + j] =
            quatAt(fingerQuats_.data() + (nearest[q] * fingerJoints_ + j) * 4);
  }
  return out;
}

} // namespace twh
