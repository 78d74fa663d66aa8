#include "render/OffscreenRenderer.h"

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

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(int samples) {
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
  out->context_->doneCurrent();
  return out;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_ && surface_ && context_->makeCurrent(surface_.get())) {
    if (renderer_) renderer_->release();
    multisampled_.reset();
    resolved_.reset();
    context_->doneCurrent();
  }
}

std::string OffscreenRenderer::description() const {
  return description_;
}

Result<Done> OffscreenRenderer::ensureFramebuffers(int width, int height) {
  const QSize size(width, height);
  if (resolved_ && resolved_->size() == size) return Done{};
  multisampled_.reset();
  resolved_.reset();
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setInternalTextureFormat(GL_RGBA8);
  if (samples_ > 1) {
    format.setSamples(samples_);
    multisampled_ = std::make_unique<QOpenGLFramebufferObject>(size, format);
    if (!multisampled_->isValid())
      return Error{"", 0, "could not create a multisampled framebuffer"};
  }
  QOpenGLFramebufferObjectFormat plain;
  plain.setAttachment(samples_ > 1 ? QOpenGLFramebufferObject::NoAttachment
                                   : QOpenGLFramebufferObject::CombinedDepthStencil);
  plain.setInternalTextureFormat(GL_RGBA8);
  resolved_ = std::make_unique<QOpenGLFramebufferObject>(size, plain);
  if (!resolved_->isValid()) return Error{"", 0, "could not create a framebuffer"};
  return Done{};
}

Result<QImage> OffscreenRenderer::render(const Scene& scene, Layout layout,
                                         std::span<const SceneView> views, int width, int height) {
  return render(std::span<const Scene>(&scene, 1), layout, views, width, height);
}

Result<QImage> OffscreenRenderer::render(std::span<const Scene> scenes, Layout layout,
                                         std::span<const SceneView> views, int width, int height) {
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
  if (auto ready = ensureFramebuffers(width, height); !ready) {
    context_->doneCurrent();
    return ready.error();
  }
  QOpenGLFramebufferObject* target = multisampled_ ? multisampled_.get() : resolved_.get();
  target->bind();
  auto* gl = context_->extraFunctions();
  gl->glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  gl->glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const std::vector<Pane> panes = layoutPanes(layout, width, height);
  for (std::size_t i = 0; i < panes.size(); ++i) {
    const Pane& pane = panes[i];
    renderer_->draw(scenes[scenes.size() == 1 ? 0 : i], views[i].camera,
                    {pane.x, height - pane.y - pane.height, pane.width, pane.height});
  }
  if (multisampled_)
    QOpenGLFramebufferObject::blitFramebuffer(resolved_.get(), multisampled_.get());
  QImage image = resolved_->toImage(true).convertToFormat(QImage::Format_RGB32);
  target->release();
  context_->doneCurrent();
  QPainter painter(&image);
  if (scenes.size() == 1)
    paintPaneOverlay(painter, scenes[0], panes, views);
  else
    for (std::size_t i = 0; i < panes.size(); ++i)
      paintPaneOverlay(painter, scenes[i], {panes[i]}, views.subspan(i, 1));
  painter.end();
  return image;
}

} // namespace twh::render
