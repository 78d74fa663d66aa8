#pragma once

#include "core/motion/Transform.h"
#include "render/Camera.h"
#include "render/Scene.h"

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

/// A joint of one of a scene's characters.
struct SceneJoint {
  std::size_t character = 0; ///< index in Scene::characters
  std::size_t joint = 0;     ///< index in that character's pose
  bool operator==(const SceneJoint&) const = default;
};

/// As pickJoint, over every character of `scene` (both participants of a dyadic take): the
/// nearest joint on screen of any of them; on a tie the earlier character wins.
std::optional<SceneJoint> pickSceneJoint(const render::Scene& scene, const render::Camera& camera,
                                         int width, int height, glm::vec2 point,
                                         float radius = kJointPickRadiusPixels);

} // namespace twh::studio
