#include "render/OffscreenRenderer.h"

#include "render/FxaaPass.h"
#include "render/PaneOverlay.h"
#include "render/SceneRenderer.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QSurfaceFormat>
#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

namespace twh::render {

OffscreenRenderer::OffscreenRenderer() = default;

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(int samples, bool fxaa) {
  if (!QGuiApplication::instance())
    return Error{"", 0, "offscreen rendering needs a QGuiApplication"};
  std::unique_ptr<OffscreenRenderer> out(new OffscreenRenderer);
  out->samples_ = std::clamp(samples, 0, 16);
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  out->context_ = std::make_unique<QOpenGLContext>();
  out->context_->setFormat(format);
  if (!out->context_->create())
    return Error{
        "", 0,
        "could not create an OpenGL 3.3 core context (is Mesa's libgl1-mesa-dri installed?)"};
  out->surface_ = std::make_unique<QOffscreenSurface>();
  out->surface_->setFormat(out->context_->format());
  out->surface_->create();
  if (!out->surface_->isValid() || !out->context_->makeCurrent(out->surface_.get()))
    return Error{"", 0, "could not make the OpenGL context current on an offscreen surface"};
  auto* gl = out->context_->functions();
  out->description_ = std::string(reinterpret_cast<const char*>(gl->glGetString(GL_VENDOR))) +
                      ", " + reinterpret_cast<const char*>(gl->glGetString(GL_RENDERER)) + ", " +
                      reinterpret_cast<const char*>(gl->glGetString(GL_VERSION));
  out->renderer_ = std::make_unique<SceneRenderer>();
  if (auto ready = out->renderer_->initialize(); !ready) return ready.error();
  if (fxaa) {
    out->fxaa_ = std::make_unique<FxaaPass>();
    if (auto ready = out->fxaa_->initialize(*out->context_->extraFunctions()); !ready)
      return ready.error();
  }
  out->context_->doneCurrent();
  return out;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
    if (renderer_) renderer_->release();
    if (fxaa_) fxaa_->release();
    for (Targets& targets : targets_)
      targets = {};
    context_->doneCurrent();
  }
}

std::string OffscreenRenderer::description() const {
  return description_;
}

std::uint64_t OffscreenRenderer::backdropCopies() const {
  return renderer_->backdrop().copies();
}

std::uint64_t OffscreenRenderer::backdropBuilds() const {
  return renderer_->backdrop().builds();
}

Result<Done> OffscreenRenderer::ensureFramebuffers(Targets& targets, int width, int height) {
  const QSize size(width, height);
  if (targets.resolved && targets.resolved->size() == size) return Done{};
  targets = {};
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setInternalTextureFormat(GL_RGBA8);
  if (samples_ > 1) {
    format.setSamples(samples_);
    targets.multisampled = std::make_unique<QOpenGLFramebufferObject>(size, format);
    if (!targets.multisampled->isValid())
      return Error{"", 0, "could not create a multisampled framebuffer"};
  }
  QOpenGLFramebufferObjectFormat plain;
  plain.setAttachment(samples_ > 1 ? QOpenGLFramebufferObject::NoAttachment
                                   : QOpenGLFramebufferObject::CombinedDepthStencil);
  plain.setInternalTextureFormat(GL_RGBA8);
  targets.resolved = std::make_unique<QOpenGLFramebufferObject>(size, plain);
  if (!targets.resolved->isValid()) return Error{"", 0, "could not create a framebuffer"};
  if (fxaa_) {
    QOpenGLFramebufferObjectFormat colourOnly;
    colourOnly.setInternalTextureFormat(GL_RGBA8);
    targets.smoothed = std::make_unique<QOpenGLFramebufferObject>(size, colourOnly);
    if (!targets.smoothed->isValid()) return Error{"", 0, "could not create the FXAA framebuffer"};
  }
  return Done{};
}

Result<QImage> OffscreenRenderer::render(const Scene& scene, Layout layout,
                                         std::span<const SceneView> views, int width, int height) {
  return render(std::span<const Scene>(&scene, 1), layout, views, width, height);
}

Result<QImage> OffscreenRenderer::render(std::span<const Scene> scenes, Layout layout,
                                         std::span<const SceneView> views, int width, int height) {
  if (!submitted_.empty())
    return Error{"", 0, "render() while frames are in flight: collect them first"};
  if (auto submittedFrame = submit(scenes, layout, views, width, height); !submittedFrame)
    return submittedFrame.error();
  return collect();
}

Result<Done> OffscreenRenderer::submit(std::span<const Scene> scenes, Layout layout,
                                       std::span<const SceneView> views, int width, int height) {
  if (submitted_.size() >= kInFlight)
    return Error{"", 0,
                 std::to_string(kInFlight) + " frames are in flight: collect one before "
                                             "submitting another"};
  if (scenes.size() != 1 && int(scenes.size()) != paneCount(layout))
    return Error{"", 0,
                 "the layout has " + std::to_string(paneCount(layout)) + " panes but " +
                     std::to_string(scenes.size()) + " scenes were given"};
  if (int(views.size()) != paneCount(layout))
    return Error{"", 0,
                 "the layout has " + std::to_string(paneCount(layout)) + " panes but " +
                     std::to_string(views.size()) + " views were given"};
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    return Error{"", 0,
                 "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 16x16 to 8192x8192"};
  if (!context_->makeCurrent(surface_.get()))
    return Error{"", 0, "could not make the OpenGL context current"};
  // Frames in flight take turns: a frame never draws into one not yet read back.
  const std::size_t slot = submissions_ % kInFlight;
  Targets& targets = targets_[slot];
  if (auto ready = ensureFramebuffers(targets, width, height); !ready) {
    context_->doneCurrent();
    return ready.error();
  }
  QOpenGLFramebufferObject* target =
      targets.multisampled ? targets.multisampled.get() : targets.resolved.get();
  target->bind();
  auto* gl = context_->extraFunctions();
  gl->glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT); // the depth: by drawFrame
  Submitted frame;
  frame.targets = slot;
  frame.panes = layoutPanes(layout, width, height);
  frame.width = width, frame.height = height;
  std::vector<PaneDraw> panes;
  for (std::size_t i = 0; i < frame.panes.size(); ++i) {
    const Pane& pane = frame.panes[i];
    panes.push_back({&scenes[scenes.size() == 1 ? 0 : i],
                     views[i].camera,
                     {pane.x, height - pane.y - pane.height, pane.width, pane.height}});
  }
  renderer_->drawFrame(panes);
  if (targets.multisampled)
    QOpenGLFramebufferObject::blitFramebuffer(targets.resolved.get(), targets.multisampled.get());
  if (fxaa_) {
    // Background, floor and labels have no hard edges: smooth only where characters are.
    // Only those regions of `smoothed` are drawn and read back: copying the rest over from
    // `resolved` (a blit) would make this thread wait for the frame's rasterisation.
    for (std::size_t i = 0; i < frame.panes.size(); ++i)
      frame.smoothedRegions.push_back(FxaaPass::characterRegion(
          scenes[scenes.size() == 1 ? 0 : i], views[i].camera, frame.panes[i], height));
    targets.smoothed->bind();
    fxaa_->apply(targets.resolved->texture(), width, height, frame.smoothedRegions);
  }
  // Hands the frame to Mesa's rasteriser threads now, not at the read-back.
  gl->glFlush();
  context_->doneCurrent();
  frame.scenes.assign(scenes.begin(), scenes.end());
  frame.views.assign(views.begin(), views.end());
  submitted_.push_back(std::move(frame));
  ++submissions_;
  return Done{};
}

Result<QImage> OffscreenRenderer::collect() {
  if (submitted_.empty()) return Error{"", 0, "no frame was submitted"};
  Submitted frame = std::move(submitted_.front());
  submitted_.pop_front();
  if (!context_->makeCurrent(surface_.get()))
    return Error{"", 0, "could not make the OpenGL context current"};
  Targets& targets = targets_[frame.targets];
  // Every pass leaves alpha at 1, so the BGRA bytes are a ready Format_RGB32 image,
  // bottom row first: the whole picture, then the smoothed regions over it.
  QImage image(frame.width, frame.height, QImage::Format_RGB32);
  auto* gl = context_->extraFunctions();
  gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  targets.resolved->bind();
  gl->glReadPixels(0, 0, frame.width, frame.height, GL_BGRA, GL_UNSIGNED_BYTE, image.bits());
  if (targets.smoothed) {
    targets.smoothed->bind();
    gl->glPixelStorei(GL_PACK_ROW_LENGTH, frame.width);
    for (const FxaaPass::Region& region : frame.smoothedRegions)
      if (region.width > 0 && region.height > 0)
        gl->glReadPixels(
            region.x, region.y, region.width, region.height, GL_BGRA, GL_UNSIGNED_BYTE,
            image.bits() +
                (std::size_t(region.y) * std::size_t(frame.width) + std::size_t(region.x)) * 4);
    gl->glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  }
  QOpenGLFramebufferObject::bindDefault();
  context_->doneCurrent();
  image.mirror();
  QPainter painter(&image);
  if (frame.scenes.size() == 1)
    paintPaneOverlay(painter, frame.scenes[0], frame.panes, frame.views);
  else
    for (std::size_t i = 0; i < frame.panes.size(); ++i)
      paintPaneOverlay(painter, frame.scenes[i], {frame.panes[i]},
                       std::span<const SceneView>(frame.views).subspan(i, 1));
  painter.end();
  return image;
}

} // namespace twh::render
