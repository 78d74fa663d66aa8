#pragma once

#include "core/synthesis/SynthesisLayout.h"
#include "core/synthesis/TakeFrames.h"

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace twh {

/// The fixed rotation axis of each distal finger joint (left 10 then right 10, in
/// kDistalFingers order), in the joint's parent frame; unit vectors. Stored in the model file.
using DistalAxes = std::array<glm::dvec3, 2 * kDistalFingers.size()>;

/// Accumulates the principal rotation axis of each distal joint over training frames: the
/// dominant eigenvector of sum(v v^T) over the rotation vectors v = axis * angle, signed
/// so that the mean angle is positive. A joint that never moves gets +Z.
class DistalAxisEstimator {
public:
  void add(const TakeFrames& take);
  DistalAxes axes() const;

private:
  std::array<std::array<double, 9>, 2 * kDistalFingers.size()> scatter_{};
  std::array<glm::dvec3, 2 * kDistalFingers.size()> sum_{};
};

/// The 136 outputs of every frame of a take (values then velocities, SynthesisLayout.h):
/// proximal quaternions as captured, distal joints as their twist angle about the axis.
std::vector<float> encodeOutputs(const TakeFrames& take, const DistalAxes& axes);

/// Local rotations of the 32 finger joints (SkeletonJoints::fingers order) from the first
/// kFingerValueDim values of each output frame: proximal quaternions normalised (a zero
/// one becomes the identity), distal angles turned about their axes. frames x 32, row-major.
std::vector<glm::dquat> decodeFingerRotations(std::span<const float> outputs, std::size_t stride,
                                              std::size_t frames, const DistalAxes& axes);

} // namespace twh
