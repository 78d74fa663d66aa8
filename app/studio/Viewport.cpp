#include "app/studio/Viewport.h"

#include "core/motion/ForwardKinematics.h"
#include "render/Layout.h"
#include "render/PaneOverlay.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QPainter>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace twh::studio {

namespace {
constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kZoomPerNotch = 1.15f;
} // namespace

Viewport::Viewport(QWidget* parent)
    : QOpenGLWidget(parent), renderer_(std::make_unique<render::SceneRenderer>()) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  setFormat(format);
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::ClickFocus);
}

Viewport::~Viewport() {
  releaseGL();
  // The base class destroys the context after this object's members are gone.
  if (context()) disconnect(context(), nullptr, this, nullptr);
}

void Viewport::setTake(std::shared_ptr<const LoadedTake> take) {
  take_ = std::move(take);
  scene_.characters.clear();
  frame_ = 0;
  if (take_) {
    auto mesh = render::CharacterMesh::build(take_->motion.skeleton);
    if (mesh) {
      render::SceneCharacter character;
      character.mesh = mesh.value();
      character.pose =
          take_->motion.frameCount > 0 ? worldPose(take_->motion, 0) : std::vector<Transform>{};
      scene_.characters.push_back(std::move(character));
    } else {
      glError_ = QString::fromStdString(mesh.error().text());
    }
  }
  camera_ = render::presetCamera(preset_, scene_, aspect());
  update();
}

void Viewport::setFrame(std::int64_t frame) {
  if (!take_ || scene_.characters.empty() || take_->motion.frameCount == 0) return;
  frame = std::clamp<std::int64_t>(frame, 0, std::int64_t(take_->motion.frameCount) - 1);
  if (frame == frame_) return;
  frame_ = frame;
  scene_.characters.front().pose = worldPose(take_->motion, std::size_t(frame));
  if (preset_ == render::CameraPreset::Follow)
    camera_ = render::presetCamera(preset_, scene_, aspect());
  update();
}

void Viewport::setGhosts(std::vector<ModelMotion> ghosts) {
  ghosts_ = std::move(ghosts);
  update();
}

void Viewport::setComparePanes(std::vector<ModelMotion> panes) {
  if (panes.size() > 4) panes.resize(4);
  compare_ = std::move(panes);
  update();
}

void Viewport::setPreset(render::CameraPreset preset) {
  preset_ = preset;
  camera_ = render::presetCamera(preset_, scene_, aspect());
  update();
}

void Viewport::setDrawMode(render::DrawMode mode) {
  scene_.mode = mode;
  update();
}

float Viewport::aspect() const {
  return float(std::max(width(), 1)) / float(std::max(height(), 1));
}

void Viewport::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::releaseGL,
          Qt::UniqueConnection);
  const auto ready = renderer_->initialize();
  glError_ = ready ? QString() : QString::fromStdString(ready.error().text());
}

void Viewport::releaseGL() {
  if (!renderer_->initialized()) return;
  makeCurrent();
  renderer_->release();
  doneCurrent();
}

void Viewport::paintGL() {
  const qreal ratio = devicePixelRatioF();
  const int w = int(std::lround(width() * ratio));
  const int h = int(std::lround(height() * ratio));
  const render::Layout layout = compare_.empty() ? render::Layout::Single : render::Layout::Grid;
  const std::vector<render::Pane> pixels = render::layoutPanes(layout, w, h);
  std::vector<render::Scene> scenes;
  if (compare_.empty()) scenes.push_back(withGhosts(scene_, ghosts_, frame_));
  for (const ModelMotion& pane : compare_)
    scenes.push_back(paneScene(scene_, pane, frame_));
  if (renderer_->initialized())
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      const render::Pane& p = pixels[i];
      renderer_->draw(scenes[i], camera_,
                      render::Viewport{p.x, h - p.y - p.height, p.width, p.height});
    }

  QPainter painter(this);
  if (!glError_.isEmpty() || !renderer_->initialized()) {
    painter.fillRect(rect(), QColor(0x2b, 0x2e, 0x33));
    painter.setPen(QColor(0xff, 0x90, 0x90));
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The 3D view cannot draw: %1").arg(glError_));
    return;
  }
  const std::vector<render::Pane> panes = render::layoutPanes(layout, width(), height());
  std::vector<render::SceneView> views;
  if (compare_.empty()) views.push_back({camera_, std::string(render::cameraPresetName(preset_))});
  for (const ModelMotion& pane : compare_)
    views.push_back({camera_, pane.label});
  for (std::size_t i = 0; i < views.size(); ++i)
    render::paintPaneOverlay(painter, scenes[i], {panes[i]}, std::span(&views[i], 1));
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position().toPoint();
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  const QPoint now = event->position().toPoint();
  const QPoint delta = now - lastMouse_;
  lastMouse_ = now;
  if (event->buttons() & Qt::LeftButton) {
    camera_.orbit(-delta.x() * kOrbitDegreesPerPixel, delta.y() * kOrbitDegreesPerPixel);
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    const float perPixel = 1.0f / float(std::max(height(), 1));
    camera_.pan(-delta.x() * perPixel, delta.y() * perPixel);
  } else {
    return;
  }
  update();
}

void Viewport::wheelEvent(QWheelEvent* event) {
  camera_.zoom(std::pow(kZoomPerNotch, event->angleDelta().y() / 120.0f));
  update();
  event->accept();
}

} // namespace twh::studio
