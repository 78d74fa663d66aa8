#pragma once

#include "core/Error.h"
#include "render/Layout.h"
#include "render/ReadbackThread.h"
#include "render/Scene.h"

#include <QImage>
#include <array>
#include <deque>
#include <future>
#include <memory>
#include <span>
#include <string>
#include <vector>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace twh::render {

class SceneRenderer;

/// Renders scenes to images with its own OpenGL 3.3 core context, through the same
/// SceneRenderer a widget uses: the path of `twh render`, video export and the tests.
/// Anti-aliasing by multisampling (resolved by a blit), by FXAA on the pixels read back
/// (CpuFxaa, over the characters' regions), or both. Images are Format_RGBX8888.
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

  /// The same with views placed freely: each draws its scene (an index into `scenes`)
  /// through its camera into its area, which must lie within the image; a view over an
  /// earlier one (an inset) covers it.
  Result<QImage> render(std::span<const Scene> scenes, std::span<const FrameView> views, int width,
                        int height);

  /// render() in two halves, so that a sequence of frames overlaps: submit() issues a
  /// frame's drawing into a framebuffer of its own and returns while Mesa's threads
  /// rasterise it (a ReadbackThread then reads and smooths it); collect() takes the oldest
  /// submitted frame's pixels (waiting for them) and paints its labels. Up to kInFlight frames may
  /// be submitted and not yet collected; render() needs none in flight.
  Result<Done> submit(std::span<const Scene> scenes, Layout layout,
                      std::span<const SceneView> views, int width, int height);
  Result<Done> submit(std::span<const Scene> scenes, std::span<const FrameView> views, int width,
                      int height);
  Result<QImage> collect();
  std::size_t inFlight() const { return submitted_.size(); }
  /// Forgets the frames in flight (after a failure or a cancel part way).
  void discardInFlight() { submitted_.clear(); }
  static constexpr std::size_t kInFlight = 2;

  /// "vendor, renderer, version" of the context, for reports.
  std::string description() const;
  /// Frames whose backdrop was a copy of a kept image, and such images built (Backdrop).
  std::uint64_t backdropCopies() const;
  std::uint64_t backdropBuilds() const;

private:
  /// The framebuffers of one frame in flight.
  struct Targets {
    std::unique_ptr<QOpenGLFramebufferObject> multisampled; ///< drawn into with MSAA
    std::unique_ptr<QOpenGLFramebufferObject> resolved; ///< the picture (drawn into without MSAA)
  };
  /// A submitted frame: its pixels to come and what its labels need.
  struct Submitted {
    std::future<Result<QImage>> pixels; ///< from readback_, smoothed and top row first
    std::vector<Scene> scenes;
    std::vector<FrameView> views;
  };

  OffscreenRenderer();
  Result<Done> ensureFramebuffers(Targets& targets, int width, int height);

  int samples_ = 4;
  std::unique_ptr<QOpenGLContext> context_;
  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<SceneRenderer> renderer_;
  bool fxaa_ = false;
  std::array<Targets, kInFlight> targets_;
  std::unique_ptr<ReadbackThread> readback_; ///< stops before the context goes
  std::deque<Submitted> submitted_;
  std::size_t submissions_ = 0;
  std::string description_;
};

} // namespace twh::render
