#include "app/studio/view/ModelOverlay.h"

#include "core/motion/ForwardKinematics.h"
#include "core/motion/Motion.h"

#include <optional>

namespace twh::studio {

namespace {
std::optional<std::vector<Transform>> poseAt(const ModelMotion& source, std::int64_t frame) {
  if (!source.motion || frame < std::int64_t(source.firstFrame)) return std::nullopt;
  const auto local = std::size_t(frame) - source.firstFrame;
  if (local >= source.motion->frameCount) return std::nullopt;
  return worldPose(*source.motion, local);
}
} // namespace

render::Scene withGhosts(const render::Scene& base, const std::vector<ModelMotion>& ghosts,
                         std::int64_t frame) {
  render::Scene scene = base;
  if (scene.characters.empty()) return scene;
  for (const ModelMotion& ghost : ghosts)
    if (auto pose = poseAt(ghost, frame))
      scene.characters.front().ghosts.push_back({std::move(*pose), ghost.colour, ghost.label});
  return scene;
}

render::Scene paneScene(const render::Scene& base, const ModelMotion& pane, std::int64_t frame) {
  render::Scene scene = base;
  if (scene.characters.empty()) return scene;
  scene.characters.front().ghosts.clear();
  if (auto pose = poseAt(pane, frame)) scene.characters.front().pose = std::move(*pose);
  return scene;
}

} // namespace twh::studio
