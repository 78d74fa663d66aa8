#pragma once

#include "render/Layout.h"
#include "render/Scene.h"

#include <span>
#include <vector>

class QPainter;

namespace twh::render {

/// Paints each pane's label (top left) and, when the scene shows ghost hands, a legend of
/// their colours (bottom left) with QPainter over an image or widget already drawn.
/// Views beyond the panes, and panes beyond the views, are ignored.
void paintPaneOverlay(QPainter& painter, const Scene& scene, const std::vector<Pane>& panes,
                      std::span<const SceneView> views);

} // namespace twh::render
