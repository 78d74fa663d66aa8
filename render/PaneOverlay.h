#pragma once

#include "render/Layout.h"
#include "render/Scene.h"

#include <span>
#include <vector>

class QPainter;

namespace twh::render {

/// Paints each view's label (top left of its area) and, when its scene shows ghost hands and
/// the view asks for it, a legend of their colours (bottom left) with QPainter over an image
/// or widget already drawn. Views whose scene index is out of range are ignored.
void paintViewOverlays(QPainter& painter, std::span<const Scene> scenes,
                       std::span<const FrameView> views);

} // namespace twh::render
