#pragma once

#include "core/synthesis/Normalisation.h"
#include "core/synthesis/TakeFrames.h"

#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <vector>

namespace twh {

/// The two baselines `twh eval` compares models with, built from a training set of takes
/// at the model rate (10 fps):
///  - mean pose: per finger joint, the normalised sum of its training rotations (each
///    aligned to the hemisphere of the first), on every frame;
///  - nearest neighbour: for each frame, the captured fingers of the training frame whose
///    inputs are closest in Euclidean distance after normalising every input dimension
///    by the training set's mean and std (all 184 inputs: upper-body rotations, their
///    velocities, head-to-wrist transforms, loudness and alpha ratio). Exact brute-force
///    search: queries x training frames x 184 multiply-adds, in blocks of queries so each
///    training row is read once per block; the training set is held in memory (184 + 128
///    floats a frame, 1.25 KB).
class FingerBaselines {
public:
  /// Adds a training take; takes without finger capture are ignored.
  void add(const TakeFrames& take);
  /// Training frames added so far.
  std::size_t frames() const { return frames_; }

  /// Call once after the last add() and before the queries (frames() > 0).
  void finish();

  /// The mean pose on `frames` frames: frames x kFingerJointCount local rotations.
  std::vector<glm::dquat> meanPose(std::size_t frames) const;
  /// The nearest neighbour's fingers of each frame of `take` (raw inputs, as extracted):
  /// take.frames x kFingerJointCount local rotations.
  std::vector<glm::dquat> nearestNeighbour(const TakeFrames& take) const;

private:
  static constexpr std::size_t kPaddedDim = 192; ///< kInputDim rounded up to 16 lanes

  std::size_t frames_ = 0;
  std::vector<float> inputs_;      ///< frames x kPaddedDim, normalised after finish()
  std::vector<float> norms_;       ///< |row|^2 of each normalised row
  std::vector<float> fingerQuats_; ///< frames x kFingerJointCount x 4
  Normalisation normalisation_;
  std::vector<glm::dquat> mean_;
};

} // namespace twh
