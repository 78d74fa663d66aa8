#include "app/studio/view/JointPicking.h"

#include <glm/geometric.hpp>

namespace twh::studio {

namespace {
float screenDistance(const Transform& joint, const render::Camera& camera, int width, int height,
                     glm::vec2 point) {
  return glm::distance(glm::vec2(camera.project(glm::vec3(joint.translation), width, height)),
                       point);
}
} // namespace

std::optional<std::size_t> pickJoint(std::span<const Transform> pose, const render::Camera& camera,
                                     int width, int height, glm::vec2 point, float radius) {
  std::optional<std::size_t> best;
  float bestDistance = 0.0f;
  for (std::size_t i = 0; i < pose.size(); ++i) {
    const glm::vec3 screen = camera.project(glm::vec3(pose[i].translation), width, height);
    if (screen.z <= 0.0f) continue;
    const float distance = glm::distance(glm::vec2(screen), point);
    if (distance <= radius && (!best || distance < bestDistance)) {
      bestDistance = distance;
      best = i;
    }
  }
  return best;
}

std::optional<SceneJoint> pickSceneJoint(const render::Scene& scene, const render::Camera& camera,
                                         int width, int height, glm::vec2 point, float radius) {
  std::optional<SceneJoint> best;
  float bestDistance = 0.0f;
  for (std::size_t c = 0; c < scene.characters.size(); ++c) {
    const auto& pose = scene.characters[c].pose;
    const auto joint = pickJoint(pose, camera, width, height, point, radius);
    if (!joint) continue;
    const float distance = screenDistance(pose[*joint], camera, width, height, point);
    if (!best || distance < bestDistance) {
      best = SceneJoint{c, *joint};
      bestDistance = distance;
    }
  }
  return best;
}

} // namespace twh::studio
