#pragma once

#include "core/synthesis/SynthesisLayout.h"
#include "core/synthesis/TakeFrames.h"

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace twh {

/// The fixed rotation axis of each distal finger joint (the layout's distal joints, left
/// hand then right), in the joint's parent frame; unit vectors. Stored in the model file.
using DistalAxes = std::vector<glm::dvec3>;

/// Accumulates the principal rotation axis of each distal joint over training frames: the
/// dominant eigenvector of sum(v v^T) over the rotation vectors v = axis * angle, signed
/// so that the mean angle is positive. A joint that never moves gets +Z.
class DistalAxisEstimator {
public:
  explicit DistalAxisEstimator(const SynthesisLayout& layout);
  /// Adds a take extracted with the same layout.
  void add(const TakeFrames& take);
  DistalAxes axes() const;

private:
  std::vector<std::size_t> joints_; ///< the distal joints, indices into the finger joints
  std::size_t fingerJoints_;
  std::vector<std::array<double, 9>> scatter_;
  std::vector<glm::dvec3> sum_;
};

/// The outputs of every frame of a take (values then velocities, SynthesisLayout.h):
/// proximal quaternions as captured, distal joints as their twist angle about the axis.
std::vector<float> encodeOutputs(const TakeFrames& take, const SynthesisLayout& layout,
                                 const DistalAxes& axes);

/// Local rotations of the layout's finger joints from the first fingerValueDim() values of
/// each output frame: proximal quaternions normalised (a zero one becomes the identity),
/// distal angles turned about their axes. frames x fingerJointCount(), row-major.
std::vector<glm::dquat> decodeFingerRotations(std::span<const float> outputs, std::size_t stride,
                                              std::size_t frames, const SynthesisLayout& layout,
                                              const DistalAxes& axes);

} // namespace twh
