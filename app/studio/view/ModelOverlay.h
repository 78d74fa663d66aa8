#pragma once

#include "render/Scene.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace twh {
struct Motion;
}

namespace twh::studio {

/// A version of the take's motion drawn in the 3D view: a model's output over frames
/// [firstFrame, firstFrame + motion->frameCount) of the take, or the capture itself.
struct ModelMotion {
  std::shared_ptr<const Motion> motion; ///< same skeleton as the take; null: nothing to show
  std::size_t firstFrame = 0;
  glm::vec3 colour{0.9f, 0.2f, 0.7f};
  std::string label;
};

/// The scene with each motion's hands at take frame `frame` added as ghost hands of the
/// first character; motions that do not cover the frame are left out.
render::Scene withGhosts(const render::Scene& base, const std::vector<ModelMotion>& ghosts,
                         std::int64_t frame);

/// The scene of one compare pane: the first character posed by the motion at take frame
/// `frame` (as captured where the motion does not cover it), without ghosts.
render::Scene paneScene(const render::Scene& base, const ModelMotion& pane, std::int64_t frame);

} // namespace twh::studio
