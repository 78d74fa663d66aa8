#include "render/OffscreenRenderer.h"

#include "render/FxaaRegion.h"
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
  out->fxaa_ = fxaa;
  out->context_->doneCurrent();
  auto readback = ReadbackThread::create(*out->context_, fxaa);
  if (!readback) return readback.error();
  out->readback_ = std::move(readback.value());
  return out;
}

OffscreenRenderer::~OffscreenRenderer() {
  submitted_.clear();
  readback_.reset();
  if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
    if (renderer_) renderer_->release();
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
  return Done{};
}

namespace {

bool overlap(const Pane& a, const Pane& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

} // namespace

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

Result<QImage> OffscreenRenderer::render(std::span<const Scene> scenes,
                                         std::span<const FrameView> views, int width, int height) {
  if (!submitted_.empty())
    return Error{"", 0, "render() while frames are in flight: collect them first"};
  if (auto submittedFrame = submit(scenes, views, width, height); !submittedFrame)
    return submittedFrame.error();
  return collect();
}

Result<Done> OffscreenRenderer::submit(std::span<const Scene> scenes, Layout layout,
                                       std::span<const SceneView> views, int width, int height) {
  if (scenes.size() != 1 && int(scenes.size()) != paneCount(layout))
    return Error{"", 0,
                 "the layout has " + std::to_string(paneCount(layout)) + " panes but " +
                     std::to_string(scenes.size()) + " scenes were given"};
  if (int(views.size()) != paneCount(layout))
    return Error{"", 0,
                 "the layout has " + std::to_string(paneCount(layout)) + " panes but " +
                     std::to_string(views.size()) + " views were given"};
  const std::vector<Pane> panes = layoutPanes(layout, width, height);
  std::vector<FrameView> placed;
  for (std::size_t i = 0; i < panes.size(); ++i)
    placed.push_back({panes[i], views[i].camera, views[i].label, scenes.size() == 1 ? 0 : i});
  return submit(scenes, placed, width, height);
}

Result<Done> OffscreenRenderer::submit(std::span<const Scene> scenes,
                                       std::span<const FrameView> views, int width, int height) {
  if (submitted_.size() >= kInFlight)
    return Error{"", 0,
                 std::to_string(kInFlight) + " frames are in flight: collect one before "
                                             "submitting another"};
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    return Error{"", 0,
                 "image size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 16x16 to 8192x8192"};
  for (const FrameView& view : views) {
    const Pane& a = view.area;
    if (view.scene >= scenes.size())
      return Error{"", 0,
                   "a view shows scene " + std::to_string(view.scene) + " of " +
                       std::to_string(scenes.size())};
    if (a.x < 0 || a.y < 0 || a.width < 1 || a.height < 1 || a.x + a.width > width ||
        a.y + a.height > height)
      return Error{"", 0,
                   "a view's area lies outside the " + std::to_string(width) + "x" +
                       std::to_string(height) + " image"};
  }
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
  // A view over another (an inset) is drawn after it, in a pass of its own: each pass
  // starts from a clear depth and draws its backdrops first.
  std::vector<std::vector<PaneDraw>> passes;
  std::vector<std::size_t> passOf;
  ReadbackThread::Frame drawn{targets.resolved->texture(), width, height, nullptr, {}};
  for (std::size_t i = 0; i < views.size(); ++i) {
    const Pane& pane = views[i].area;
    std::size_t pass = 0;
    for (std::size_t j = 0; j < i; ++j)
      if (overlap(pane, views[j].area)) pass = std::max(pass, passOf[j] + 1);
    passOf.push_back(pass);
    if (passes.size() <= pass) passes.resize(pass + 1);
    const Scene& scene = scenes[views[i].scene];
    passes[pass].push_back({&scene,
                            views[i].camera,
                            {pane.x, height - pane.y - pane.height, pane.width, pane.height}});
    if (fxaa_) drawn.smooth.push_back(characterRegion(scene, views[i].camera, pane, height));
  }
  for (const std::vector<PaneDraw>& pass : passes)
    renderer_->drawFrame(pass);
  if (targets.multisampled)
    QOpenGLFramebufferObject::blitFramebuffer(targets.resolved.get(), targets.multisampled.get());
  // Hands the frame to Mesa's rasteriser threads now; the read-back thread waits for it.
  drawn.drawn = gl->glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl->glFlush();
  QOpenGLFramebufferObject::bindDefault();
  context_->doneCurrent();
  Submitted frame;
  frame.pixels = readback_->finish(std::move(drawn));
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
  auto pixels = frame.pixels.get();
  if (!pixels) return pixels.error();
  QImage image = std::move(pixels.value());
  QPainter painter(&image);
  paintViewOverlays(painter, frame.scenes, frame.views);
  painter.end();
  return image;
}

} // namespace twh::render
