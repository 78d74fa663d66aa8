#pragma once

#include "core/Error.h"
#include "core/synthesis/Normalisation.h"
#include "core/synthesis/TakeFrames.h"

#include <cstddef>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

namespace twh {

/// The two baselines `twh eval` compares models with, built from a training set of takes
/// at the model rate (10 fps):
///  - mean pose: per finger joint, the normalised sum of its training rotations (each
///    aligned to the hemisphere of the first), on every frame;
///  - nearest neighbour: for each frame, the captured fingers of the reference frame whose
///    inputs are closest in Euclidean distance after normalising every input dimension
///    by the reference frames' mean and std (all inputs: upper-body rotations, their
///    velocities, head-to-wrist transforms, loudness and alpha ratio). Exact brute-force
///    search: queries x reference frames x inputs multiply-adds, in blocks of queries so each
///    reference row is read once per block. The reference frames are the training frames,
///    or, past `maxReferenceFrames`, a uniform sample of them (reservoir sampling, seeded):
///    the full dataset (~1.8M frames) would need 2.2 GB and hours of search, the default
///    250,000 (~7 hours of takes) 300 MB and a few seconds per 10-minute take.
class FingerBaselines {
public:
  static constexpr std::size_t kDefaultReferenceFrames = 250'000;

  explicit FingerBaselines(std::size_t maxReferenceFrames = kDefaultReferenceFrames,
                           std::uint64_t seed = 1);

  /// Adds a training take; takes without finger capture are ignored. The first take fixes
  /// the layout; a take of another layout is refused.
  Result<Done> add(const TakeFrames& take);
  /// SynthesisLayout::fingerprint() of the takes' layout (0 before the first take).
  std::uint64_t layout() const { return layout_; }
  /// Training frames added so far (the mean pose is over all of them).
  std::size_t frames() const { return frames_; }
  /// Frames the nearest neighbour searches: min(frames(), maxReferenceFrames).
  std::size_t referenceFrames() const { return kept_; }

  /// Call once after the last add() and before the queries (frames() > 0).
  void finish();

  /// The mean pose on `frames` frames: frames x finger joints local rotations.
  std::vector<glm::dquat> meanPose(std::size_t frames) const;
  /// The nearest neighbour's fingers of each frame of `take` (raw inputs, as extracted with
  /// the training takes' layout): take.frames x finger joints local rotations.
  std::vector<glm::dquat> nearestNeighbour(const TakeFrames& take) const;

private:
  /// Writes training frame `f` of `take` into reference row `row`.
  void store(std::size_t row, const TakeFrames& take, std::size_t f);

  std::size_t maxReferenceFrames_;
  std::uint64_t layout_ = 0; ///< fingerprint of the first take's layout
  std::size_t inputDim_ = 0, paddedDim_ = 0, fingerJoints_ = 0;
  std::mt19937_64 sampler_;
  std::size_t frames_ = 0;
  std::size_t kept_ = 0;
  std::vector<float> inputs_;      ///< kept x paddedDim_ (inputDim_ rounded up to 16 lanes)
  std::vector<float> norms_;       ///< |row|^2 of each normalised row
  std::vector<float> fingerQuats_; ///< kept x fingerJoints_ x 4
  Normalisation normalisation_;
  std::vector<glm::dquat> firstPose_; ///< the hemisphere each joint's rotations are summed in
  std::vector<glm::dquat> mean_;      ///< summed in add(), normalised by finish()
};

} // namespace twh
