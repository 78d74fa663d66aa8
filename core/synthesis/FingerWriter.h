#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"

#include <glm/gtc/quaternion.hpp>
#include <span>

namespace twh {

/// The take with the rotation channels of its joints `joints` (finger joints) replaced:
/// `rotations` holds `frames` model frames (10 fps, one local rotation per joint of
/// `joints`, in that order); each take frame at time t gets the slerp between the model
/// frames around t * 10 (the last model frame past the end), written as Euler angles in the
/// joint's channel order, unwrapped to stay continuous over time. Every other channel,
/// including the finger joints' position channels, is copied exactly. Works at any take rate.
/// Refuses a joint with other than three rotation channels.
Result<Motion> writeFingerRotations(const Motion& take, std::span<const int> joints,
                                    std::span<const glm::dquat> rotations, std::size_t frames);

} // namespace twh
