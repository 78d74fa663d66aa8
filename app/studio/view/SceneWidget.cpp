#include "app/studio/view/SceneWidget.h"

#include "app/studio/view/JointPicking.h"
#include "core/motion/ForwardKinematics.h"
#include "render/Layout.h"
#include "render/PaneOverlay.h"

#include <QFontMetrics>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFunctions>
#include <QOpenGLPaintDevice>
#include <QPainter>
#include <QSurfaceFormat>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace twh::studio {

namespace {
constexpr float kOrbitDegreesPerPixel = 0.4f;
constexpr float kZoomPerNotch = 1.15f;
} // namespace

SceneWidget::SceneWidget(QWidget* parent)
    : QOpenGLWidget(parent), renderer_(std::make_unique<render::SceneRenderer>()),
      fxaa_(std::make_unique<render::FxaaPass>()) {
  // No multisampling: FXAA over the characters, as export, costs a fraction of it on a
  // software rasteriser, and lets a still camera's backdrop be copied (render::Backdrop).
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  setFormat(format);
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::ClickFocus);
  setMouseTracking(true);
}

SceneWidget::~SceneWidget() {
  releaseGL();
  // The base class destroys the context after this object's members are gone.
  if (context()) disconnect(context(), nullptr, this, nullptr);
}

void SceneWidget::setTake(std::shared_ptr<const LoadedTake> take) {
  take_ = std::move(take);
  scene_.characters.clear();
  frame_ = 0;
  if (take_) {
    auto mesh = render::CharacterMesh::build(take_->motion.skeleton, take_->roles, take_->floor);
    if (mesh) {
      render::SceneCharacter character;
      character.mesh = mesh.value();
      scene_.characters.push_back(std::move(character));
    } else {
      glError_ = QString::fromStdString(mesh.error().text());
    }
  }
  placement_ = {};
  if (!scene_.characters.empty() && take_->partner && take_->partner->frameCount > 0) {
    if (auto partnerMesh = render::CharacterMesh::build(take_->partner->skeleton,
                                                        take_->partnerRoles, take_->partnerFloor)) {
      render::SceneCharacter partner;
      partner.mesh = partnerMesh.value();
      partner.colour = render::kBodyColours[1];
      scene_.characters.push_back(std::move(partner));
      // Face to face, each hides the other from the front: the side shows both.
      if (preset_ == render::CameraPreset::Front) preset_ = render::CameraPreset::Side;
      if (take_->motion.frameCount > 0)
        placement_ = render::placePair(*scene_.characters[0].mesh, worldPose(take_->motion, 0),
                                       *scene_.characters[1].mesh, worldPose(*take_->partner, 0));
    }
  }
  poseCharacters(0);
  adjustment_ = {};
  reframe();
  update();
}

void SceneWidget::setFrame(std::int64_t frame) {
  if (!take_ || scene_.characters.empty() || take_->motion.frameCount == 0) return;
  frame = std::clamp<std::int64_t>(frame, 0, std::int64_t(take_->motion.frameCount) - 1);
  if (frame == frame_) return;
  poseCharacters(frame);
  // Compare panes are framed on the pose too: their hand cameras follow the hands.
  if (render::followsPose(preset_) ||
      (!compare_.empty() && compareLayout_ != CompareLayout::Bodies))
    reframe();
  update();
}

void SceneWidget::poseCharacters(std::int64_t frame) {
  frame_ = frame;
  if (scene_.characters.empty() || take_->motion.frameCount == 0) return;
  const Motion* motions[] = {&take_->motion, take_->partner ? &*take_->partner : nullptr};
  const Transform* placements[] = {&placement_.first, &placement_.second};
  for (std::size_t c = 0; c < std::min<std::size_t>(scene_.characters.size(), 2); ++c) {
    const Motion& motion = *motions[c];
    const auto f = std::clamp<std::int64_t>(frame, 0, std::int64_t(motion.frameCount) - 1);
    std::vector<Transform> pose = worldPose(motion, std::size_t(f));
    render::applyPlacement(*placements[c], pose);
    scene_.characters[c].pose = std::move(pose);
  }
}

void SceneWidget::setGhosts(std::vector<ModelMotion> ghosts) {
  ghosts_ = std::move(ghosts);
  update();
}

void SceneWidget::setComparePanes(std::vector<ModelMotion> panes) {
  if (panes.size() > 4) panes.resize(4);
  if (panes.empty() != compare_.empty()) adjustment_ = {};
  compare_ = std::move(panes);
  reframe();
  update();
}

void SceneWidget::setCompareLayout(CompareLayout layout) {
  compareLayout_ = layout;
  adjustment_ = {};
  reframe();
  update();
}

void SceneWidget::setReferenceGhost(bool on) {
  referenceGhost_ = on;
  update();
}

void SceneWidget::setStabilised(bool on) {
  options_.stabilised = on;
  reframe();
  update();
}

void SceneWidget::setAnnotationLabels(QStringList lines) {
  if (lines == annotationLabels_) return;
  annotationLabels_ = std::move(lines);
  update();
}

void SceneWidget::setPreset(render::CameraPreset preset) {
  preset_ = preset;
  adjustment_ = {};
  reframe();
  update();
}

void SceneWidget::setDrawMode(render::DrawMode mode) {
  scene_.mode = mode;
  update();
}

std::vector<render::FrameView> SceneWidget::presetViews() const {
  const int w = std::max(width(), 1), h = std::max(height(), 1);
  if (compare_.empty()) {
    return render::presetViews(preset_, scene_, {0, 0, w, h}, options_);
  }
  // Every pane shows the same person (the models change only the fingers), so cameras
  // framed on the captured character, without the partner, serve all and keep them in step.
  render::Scene framed = scene_;
  framed.characters.resize(std::min<std::size_t>(framed.characters.size(), 1));
  std::vector<render::FrameView> views;
  const auto add = [&](render::CameraPreset preset, const render::Pane& pane, std::size_t scene) {
    for (render::FrameView view :
         render::presetViews(preset, framed, pane, options_, compare_[scene].label)) {
      view.scene = scene;
      views.push_back(std::move(view));
    }
  };
  const int count = int(compare_.size());
  if (compareLayout_ == CompareLayout::HandRows) {
    const std::vector<render::Pane> cells = render::gridPanes(count, 2, w, h);
    for (int i = 0; i < count; ++i) {
      add(render::CameraPreset::RightHand, cells[std::size_t(2 * i)], std::size_t(i));
      add(render::CameraPreset::LeftHand, cells[std::size_t(2 * i + 1)], std::size_t(i));
    }
    return views;
  }
  const bool handPreset = preset_ == render::CameraPreset::LeftHand ||
                          preset_ == render::CameraPreset::RightHand ||
                          preset_ == render::CameraPreset::Hands;
  const render::CameraPreset preset = compareLayout_ == CompareLayout::Hands
                                          ? (handPreset ? preset_ : render::CameraPreset::Hands)
                                      : handPreset ? render::CameraPreset::Front
                                                   : preset_;
  const std::vector<render::Pane> panes =
      count <= 2 ? render::gridPanes(1, count, w, h) : render::gridPanes(2, 2, w, h);
  for (int i = 0; i < count; ++i)
    add(preset, panes[std::size_t(i)], std::size_t(i));
  return views;
}

void SceneWidget::reframe() {
  presetViews_ = presetViews();
}

std::vector<render::FrameView> SceneWidget::views() const {
  std::vector<render::FrameView> views = presetViews_;
  for (render::FrameView& view : views) {
    view.camera = adjustment_.appliedTo(view.camera);
    // A moved camera is no longer the preset's: say so rather than name the preset.
    if (compare_.empty() && adjustment_.moved()) view.label = "custom";
  }
  return views;
}

render::Camera SceneWidget::camera() const {
  const std::vector<render::FrameView> all = views();
  return all.empty() ? render::Camera{} : all.front().camera;
}

void SceneWidget::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SceneWidget::releaseGL,
          Qt::UniqueConnection);
  QOpenGLFunctions* gl = context()->functions();
  glDescription_ = QStringLiteral("%1, %2").arg(
      QString::fromLatin1(reinterpret_cast<const char*>(gl->glGetString(GL_RENDERER))),
      QString::fromLatin1(reinterpret_cast<const char*>(gl->glGetString(GL_VERSION))));
  auto ready = renderer_->initialize();
  if (ready) ready = fxaa_->initialize(*context()->extraFunctions());
  glError_ = ready ? QString() : QString::fromStdString(ready.error().text());
}

void SceneWidget::resizeGL(int, int) {
  reframe();
}

void SceneWidget::releaseGL() {
  if (!renderer_->initialized()) return;
  makeCurrent();
  renderer_->release();
  fxaa_->release();
  drawn_.reset();
  doneCurrent();
}

void SceneWidget::drawFrame(const std::vector<render::Scene>& scenes,
                            const std::vector<render::FrameView>& views, qreal ratio, int w,
                            int h) {
  if (!drawn_ || drawn_->size() != QSize(w, h)) {
    QOpenGLFramebufferObjectFormat format;
    format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
    format.setInternalTextureFormat(GL_RGBA8);
    drawn_ = std::make_unique<QOpenGLFramebufferObject>(QSize(w, h), format);
  }
  QOpenGLExtraFunctions* gl = context()->extraFunctions();
  drawn_->bind();
  gl->glClearColor(0.93f, 0.93f, 0.94f, 1.0f); // between the panes of a grid
  gl->glClear(GL_COLOR_BUFFER_BIT);
  std::vector<render::PaneDraw> panes;
  std::vector<render::FxaaPass::Region> regions;
  for (const render::FrameView& view : views) {
    const auto scaled = [ratio](int v) { return int(std::lround(v * ratio)); };
    const render::Pane p{scaled(view.area.x), scaled(view.area.y), scaled(view.area.width),
                         scaled(view.area.height)};
    const render::Scene& scene = scenes[view.scene];
    panes.push_back({&scene, view.camera, {p.x, h - p.y - p.height, p.width, p.height}});
    regions.push_back(render::FxaaPass::characterRegion(scene, view.camera, p, h));
  }
  renderer_->drawFrame(panes);
  // The picture as drawn, then the characters' parts smoothed over it. A blit with the
  // scissor test on is one llvmpipe copies tile by tile.
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  gl->glEnable(GL_SCISSOR_TEST);
  gl->glScissor(0, 0, w, h);
  gl->glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl->glDisable(GL_SCISSOR_TEST);
  gl->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
  fxaa_->apply(drawn_->texture(), w, h, regions);
}

void SceneWidget::paintGL() {
  const qreal ratio = devicePixelRatioF();
  const int w = int(std::lround(width() * ratio));
  const int h = int(std::lround(height() * ratio));
  const std::vector<render::Scene> scenes = paneScenes();
  const std::vector<render::FrameView> drawnViews = views();
  if (renderer_->initialized() && glError_.isEmpty()) drawFrame(scenes, drawnViews, ratio, w, h);

  // A paint device of its own rather than the widget: QWidget::grab() redirects a painter
  // opened on the widget into its pixmap, under the framebuffer image, so the labels would
  // be missing from window grabs (--screenshot). This one draws into the GL frame itself.
  QOpenGLPaintDevice device(QSize(w, h));
  device.setDevicePixelRatio(ratio);
  QPainter painter(&device);
  if (!glError_.isEmpty() || !renderer_->initialized()) {
    painter.fillRect(rect(), QColor(0x2b, 0x2e, 0x33));
    painter.setPen(QColor(0xff, 0x90, 0x90));
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The 3D view cannot draw: %1").arg(glError_));
    return;
  }
  render::paintViewOverlays(painter, scenes, drawnViews);
  paintAnnotationLabels(painter);
}

void SceneWidget::paintAnnotationLabels(QPainter& painter) const {
  if (annotationLabels_.isEmpty()) return;
  QFont font = painter.font();
  font.setPixelSize(std::clamp(height() / 40, 12, 20));
  painter.setFont(font);
  const QFontMetrics metrics(font);
  const int pad = metrics.height() / 3;
  int textWidth = 0;
  for (const QString& line : annotationLabels_)
    textWidth = std::max(textWidth, metrics.horizontalAdvance(line));
  const int boxWidth = textWidth + 2 * pad;
  const int boxHeight = int(annotationLabels_.size()) * metrics.height() + 2 * pad;
  const QRect box(width() - boxWidth - pad, pad, boxWidth, boxHeight);
  painter.fillRect(box, QColor(30, 32, 36, 190));
  painter.setPen(QColor(255, 236, 170));
  for (int i = 0; i < annotationLabels_.size(); ++i)
    painter.drawText(
        QRect(box.x() + pad, box.y() + pad + i * metrics.height(), textWidth, metrics.height()),
        Qt::AlignLeft | Qt::AlignVCenter, annotationLabels_[i]);
}

std::vector<render::Scene> SceneWidget::paneScenes() const {
  std::vector<render::Scene> scenes;
  if (compare_.empty()) scenes.push_back(withGhosts(scene_, ghosts_, frame_));
  for (std::size_t i = 0; i < compare_.size(); ++i) {
    scenes.push_back(paneScene(scene_, compare_[i], frame_));
    // The captured hands under a model's, so that where they part shows at a glance.
    if (i > 0 && referenceGhost_ && !scene_.characters.empty() && compare_[i].motion)
      scenes.back().characters.front().ghosts.push_back({scene_.characters.front().pose,
                                                         render::kReferenceGhostColour, "captured",
                                                         render::kReferenceGhostOpacity});
  }
  return scenes;
}

void SceneWidget::hoverAt(QPoint at) {
  std::optional<SceneJoint> picked;
  const std::vector<render::Scene> scenes = paneScenes();
  for (const render::FrameView& view : views()) {
    const render::Pane& p = view.area;
    if (!take_ || !QRect(p.x, p.y, p.width, p.height).contains(at)) continue;
    picked = pickSceneJoint(scenes[view.scene], view.camera, p.width, p.height,
                            glm::vec2(float(at.x() - p.x) + 0.5f, float(at.y() - p.y) + 0.5f));
  }
  // The second character is the partner; it only exists when the take has one.
  const Skeleton* skeleton = !picked                  ? nullptr
                             : picked->character == 0 ? &take_->motion.skeleton
                                                      : &take_->partner->skeleton;
  const QString name =
      skeleton ? QString::fromStdString(skeleton->names.at(picked->joint)) : QString();
  const int character = picked ? int(picked->character) : -1;
  const QString label = character == 1 ? tr("%1 (partner)").arg(name) : name;
  if (label.isEmpty())
    QToolTip::hideText();
  else
    QToolTip::showText(mapToGlobal(at), label, this);
  if (name == hoveredJoint_ && character == hoveredCharacter_) return;
  hoveredJoint_ = name;
  hoveredCharacter_ = character;
  emit hoveredJointChanged(label);
}

void SceneWidget::leaveEvent(QEvent*) {
  if (hoveredJoint_.isEmpty()) return;
  hoveredJoint_.clear();
  hoveredCharacter_ = -1;
  emit hoveredJointChanged({});
}

void SceneWidget::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->position().toPoint();
}

void SceneWidget::mouseMoveEvent(QMouseEvent* event) {
  const QPoint now = event->position().toPoint();
  const QPoint delta = now - lastMouse_;
  lastMouse_ = now;
  if (event->buttons() & Qt::LeftButton) {
    adjustment_.yaw = std::fmod(adjustment_.yaw - delta.x() * kOrbitDegreesPerPixel, 360.0f);
    // Beyond the pitch limit a drag would pile up turns the camera cannot make.
    const float base = presetViews_.empty() ? 0.0f : presetViews_.front().camera.pitch;
    adjustment_.pitch = std::clamp(adjustment_.pitch + delta.y() * kOrbitDegreesPerPixel,
                                   -89.5f - base, 89.5f - base);
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    const float perPixel = 1.0f / float(std::max(height(), 1));
    adjustment_.right -= delta.x() * perPixel;
    adjustment_.up += delta.y() * perPixel;
  } else {
    hoverAt(now);
    return;
  }
  update();
}

void SceneWidget::wheelEvent(QWheelEvent* event) {
  adjustment_.zoom *= std::pow(kZoomPerNotch, event->angleDelta().y() / 120.0f);
  update();
  event->accept();
}

} // namespace twh::studio
