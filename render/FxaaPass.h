#pragma once

#include "core/Error.h"
#include "render/Layout.h"
#include "render/Scene.h"

#include <memory>
#include <span>

class QOpenGLShaderProgram;
class QOpenGLExtraFunctions;

namespace twh::render {

/// Anti-aliasing as a post pass (FXAA, fxaa.frag): smooths the edges of a rendered image
/// for a fraction of what multisampling costs on a software rasteriser. The studio's
/// viewport uses it; exports smooth the pixels they read back with CpuFxaa, the same
/// algorithm on the CPU (tested: all but 0.2% of the smoothed pixels agree within a level). Owns
/// its GL objects: initialize() and release() with the same context current.
class FxaaPass {
public:
  FxaaPass();
  ~FxaaPass();
  FxaaPass(const FxaaPass&) = delete;
  FxaaPass& operator=(const FxaaPass&) = delete;

  /// Compiles the shader; the error carries the compiler's log.
  Result<Done> initialize(QOpenGLExtraFunctions& gl);
  /// Frees the GL objects; safe to call twice or before initialize().
  void release();

  /// A rectangle of the image in OpenGL's convention (origin bottom left).
  struct Region {
    int x = 0, y = 0, width = 0, height = 0;
  };

  /// The part of a pane (OpenGL's convention, in a framebuffer `height` pixels high) where
  /// the scene's characters may be: each joint projected through the camera with the reach
  /// of the surface it carries; the whole pane when a joint is near or behind the eye;
  /// empty with none. Background, floor and labels have no hard edges: only this part
  /// needs smoothing.
  static Region characterRegion(const Scene& scene, const Camera& camera, const Pane& pane,
                                int height);

  /// Draws the smoothed `texture` (an RGBA image of width x height) into the regions of
  /// the framebuffer bound now (of the same size), leaving the rest of it alone: only
  /// where something has edges to smooth need the pass be paid for.
  void apply(unsigned texture, int width, int height, std::span<const Region> regions);

private:
  QOpenGLExtraFunctions* gl_ = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> program_;
  unsigned emptyVao_ = 0;
};

} // namespace twh::render
