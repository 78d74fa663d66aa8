#pragma once

#include "render/Layout.h"
#include "render/Scene.h"

namespace twh::render {

/// A rectangle of an image in OpenGL's convention (origin bottom left) that FXAA smooths
/// (CpuFxaa).
struct FxaaRegion {
  int x = 0, y = 0, width = 0, height = 0;
};

/// The part of a pane (OpenGL's convention, in a framebuffer `height` pixels high) where
/// the scene's characters may be: each joint projected through the camera with the reach
/// of the surface it carries; the whole pane when a joint is near or behind the eye;
/// empty with none. Background, floor and labels have no hard edges: only this part
/// needs smoothing.
FxaaRegion characterRegion(const Scene& scene, const Camera& camera, const Pane& pane, int height);

} // namespace twh::render
