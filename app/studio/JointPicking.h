#pragma once

#include "core/motion/Transform.h"
#include "render/Camera.h"

#include <glm/vec2.hpp>
#include <optional>
#include <span>

namespace twh::studio {

/// Hovering picks a joint within this many pixels of the cursor.
inline constexpr float kJointPickRadiusPixels = 8.0f;

/// The joint of `pose` (world transforms) whose position lands nearest `point` in a
/// `width` x `height` view through `camera`, when it is within `radius` pixels; joints
/// behind the camera are never picked. Nullopt when no joint is close enough.
std::optional<std::size_t> pickJoint(std::span<const Transform> pose, const render::Camera& camera,
                                     int width, int height, glm::vec2 point,
                                     float radius = kJointPickRadiusPixels);

} // namespace twh::studio
