#include "render/FxaaRegion.h"

#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

namespace twh::render {
namespace {

/// Margin on each joint's surface reach (CharacterMesh::surfaceReach, measured at the bind
/// pose): blended skinning moves the surface a little off its joint's rigid path.
constexpr float kReachMargin = 1.15f;
constexpr float kReachSlackCentimetres = 2.0f;

} // namespace

FxaaRegion characterRegion(const Scene& scene, const Camera& camera, const Pane& pane, int height) {
  const FxaaRegion whole{pane.x, height - pane.y - pane.height, pane.width, pane.height};
  const float focal = 0.5f * float(pane.height) /
                      std::tan(glm::radians(std::clamp(camera.fovY, 5.0f, 120.0f)) * 0.5f);
  const float nearest = std::max(camera.distance * 0.02f, 1e-3f);
  float left = 1e30f, right = -1e30f, top = 1e30f, bottom = -1e30f;
  for (const SceneCharacter& character : scene.characters) {
    if (!character.mesh || character.pose.size() != character.mesh->jointCount()) continue;
    const std::vector<float>& surface = character.mesh->surfaceReach();
    const float slack = kReachSlackCentimetres * character.mesh->frame().unit;
    for (std::size_t j = 0; j < character.pose.size(); ++j) {
      const float reach = surface[j] * kReachMargin + slack;
      const glm::vec3 p =
          camera.project(glm::vec3(character.pose[j].translation), pane.width, pane.height);
      if (p.z <= nearest + reach) return whole;
      const float radius = reach * focal / p.z + 2.0f;
      left = std::min(left, p.x - radius), right = std::max(right, p.x + radius);
      top = std::min(top, p.y - radius), bottom = std::max(bottom, p.y + radius);
    }
  }
  const int x0 = std::clamp(int(std::floor(left)), 0, pane.width);
  const int x1 = std::clamp(int(std::ceil(right)), 0, pane.width);
  const int y0 = std::clamp(int(std::floor(top)), 0, pane.height);
  const int y1 = std::clamp(int(std::ceil(bottom)), 0, pane.height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {pane.x + x0, height - (pane.y + y1), x1 - x0, y1 - y0};
}

} // namespace twh::render
