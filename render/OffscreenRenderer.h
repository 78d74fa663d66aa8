#pragma once

#include "core/Error.h"
#include "render/Layout.h"
#include "render/Scene.h"

#include <QImage>
#include <memory>
#include <span>
#include <string>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace twh::render {

class FxaaPass;
class SceneRenderer;

/// Renders scenes to images with its own OpenGL 3.3 core context, through the same
/// SceneRenderer a widget uses: the path of `twh render`, video export and the tests.
/// Anti-aliasing by multisampling (resolved by a blit), by an FXAA post pass, or both.
/// Needs a QGuiApplication (and so an X display; see HeadlessDisplay). Framebuffers follow
/// the requested size.
class OffscreenRenderer {
public:
  /// Creates the context; `samples` is the MSAA sample count (0 or 1 turns it off,
  /// clamped to 16), `fxaa` adds the FXAA pass. Fails with a message when no 3.3 core
  /// context can be made.
  static Result<std::unique_ptr<OffscreenRenderer>> create(int samples = 4, bool fxaa = false);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws each view of the scene into its pane of the layout, then the labels and the
  /// ghost legend. Needs exactly paneCount(layout) views and a size from 16 to 8192.
  Result<QImage> render(const Scene& scene, Layout layout, std::span<const SceneView> views,
                        int width, int height);
  /// The same with a scene of its own in each pane (captured motion beside a model's, in
  /// video export's grid): needs paneCount(layout) scenes, or one shared by every pane.
  Result<QImage> render(std::span<const Scene> scenes, Layout layout,
                        std::span<const SceneView> views, int width, int height);

  /// "vendor, renderer, version" of the context, for reports.
  std::string description() const;

private:
  OffscreenRenderer();
  Result<Done> ensureFramebuffers(int width, int height);

  int samples_ = 4;
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<FxaaPass> fxaa_;                         ///< null without FXAA
  std::unique_ptr<QOpenGLFramebufferObject> multisampled_; ///< drawn into with MSAA
  std::unique_ptr<QOpenGLFramebufferObject> resolved_; ///< the picture (drawn into without MSAA)
  std::unique_ptr<QOpenGLFramebufferObject> smoothed_; ///< resolved_ after FXAA
  std::string description_;
};

} // namespace twh::render
