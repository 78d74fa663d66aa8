#include "app/studio/JointPicking.h"

#include <glm/geometric.hpp>

namespace twh::studio {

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

} // namespace twh::studio
