#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"
#include "core/synthesis/SynthesisLayout.h"

#include <glm/gtc/quaternion.hpp>
#include <span>

namespace twh {

/// The take with its 32 finger joints' rotation channels replaced: `rotations` holds
/// `frames` model frames (10 fps, kFingerJointCount local rotations each, the order of
/// SkeletonJoints::fingers); each take frame at time t gets the slerp between the model
/// frames around t * 10 (the last model frame past the end), written as Euler angles in the
/// joint's channel order, unwrapped to stay continuous over time. Every other channel,
/// including the finger joints' position channels, is copied exactly. Refuses a skeleton
/// without the layout's joints and a finger joint with other than three rotation channels.
Result<Motion> writeFingerRotations(const Motion& take, std::span<const glm::dquat> rotations,
                                    std::size_t frames);

} // namespace twh
