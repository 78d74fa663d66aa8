#include "app/studio/view/SceneWidget.h"

#include "app/studio/view/JointPicking.h"
#include "core/motion/ForwardKinematics.h"
#include "render/Layout.h"
#include "render/OffscreenRenderer.h"

#include <QFontMetrics>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace twh::studio {

namespace {
constexpr float kOrbitDegreesPerPixel = 0.4f;

bool isHandPreset(render::CameraPreset preset) {
  return preset == render::CameraPreset::LeftHand || preset == render::CameraPreset::RightHand ||
         preset == render::CameraPreset::Hands;
}

constexpr float kZoomPerNotch = 1.15f;
} // namespace

SceneWidget::SceneWidget(QWidget* parent) : QWidget(parent) {
  setMinimumSize(320, 240);
  setFocusPolicy(Qt::ClickFocus);
  setMouseTracking(true);
  // Every pixel is painted from the frame image.
  setAttribute(Qt::WA_OpaquePaintEvent);
}

SceneWidget::~SceneWidget() = default;

void SceneWidget::redraw() {
  stale_ = true;
  update();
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
  redraw();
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
  redraw();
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
  redraw();
}

void SceneWidget::setComparePanes(std::vector<ModelMotion> panes) {
  if (panes.size() > 4) panes.resize(4);
  if (panes.empty() != compare_.empty()) adjustment_ = {};
  compare_ = std::move(panes);
  reframe();
  redraw();
}

void SceneWidget::setCompareLayout(CompareLayout layout) {
  compareLayout_ = layout;
  adjustment_ = {};
  reframe();
  redraw();
}

void SceneWidget::setReferenceGhost(bool on) {
  referenceGhost_ = on;
  redraw();
}

void SceneWidget::setStabilised(bool on) {
  options_.stabilised = on;
  reframe();
  redraw();
}

void SceneWidget::setHandsInset(bool on) {
  handsInset_ = on;
  redraw();
}

void SceneWidget::setAnnotationLabels(QStringList lines) {
  if (lines == annotationLabels_) return;
  annotationLabels_ = std::move(lines);
  update(); // painted over the frame image, which stays
}

void SceneWidget::setPreset(render::CameraPreset preset) {
  preset_ = preset;
  adjustment_ = {};
  reframe();
  redraw();
}

void SceneWidget::setDrawMode(render::DrawMode mode) {
  scene_.mode = mode;
  redraw();
}

std::vector<render::FrameView> SceneWidget::presetViews() const {
  const int w = std::max(width(), 1), h = std::max(height(), 1);
  if (compare_.empty()) return render::presetViews(preset_, scene_, {0, 0, w, h}, options_);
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
  const bool handPreset = isHandPreset(preset_);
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
  const bool bodies =
      compare_.empty() ? !isHandPreset(preset_) : compareLayout_ == CompareLayout::Bodies;
  if (!handsInset_ || !bodies) return views;
  // The inset follows the hands at every frame, whatever the body view's camera does.
  render::Scene framed = scene_;
  framed.characters.resize(std::min<std::size_t>(framed.characters.size(), 1));
  const std::size_t bodyViews = views.size();
  for (std::size_t i = 0; i < bodyViews; ++i)
    for (render::FrameView inset : render::presetViews(
             render::CameraPreset::Hands, framed, render::insetPane(views[i].area), options_)) {
      inset.label.clear();
      inset.scene = views[i].scene;
      views.push_back(std::move(inset));
    }
  return views;
}

render::Camera SceneWidget::camera() const {
  const std::vector<render::FrameView> all = views();
  return all.empty() ? render::Camera{} : all.front().camera;
}

void SceneWidget::resizeEvent(QResizeEvent*) {
  reframe();
  stale_ = true;
}

void SceneWidget::setPipelined(bool on) {
  if (on == pipelined_) return;
  pipelined_ = on;
  // The frame in flight is a tick old: draw the current one again, at once.
  if (!on) redraw();
}

bool SceneWidget::ensureRenderer() {
  if (renderer_) return true;
  if (!glError_.isEmpty()) return false;
  // No multisampling: FXAA over the characters, as export, costs a fraction of it on a
  // software rasteriser, and lets a still camera's backdrop be copied (render::Backdrop).
  auto made = render::OffscreenRenderer::create(0, true);
  if (!made) {
    glError_ = QString::fromStdString(made.error().text());
    return false;
  }
  renderer_ = std::move(made.value());
  glDescription_ = QString::fromStdString(renderer_->description());
  return true;
}

void SceneWidget::collectSubmitted() {
  auto image = renderer_->collect();
  if (!image) {
    glError_ = QString::fromStdString(image.error().text());
    return;
  }
  frameImage_ = std::move(image.value());
  frameImage_.setDevicePixelRatio(devicePixelRatioF());
}

void SceneWidget::drawFrame() {
  stale_ = false;
  if (!ensureRenderer()) return;
  // A frame submitted while pipelined is shown now when still pipelined, and is out of
  // date otherwise (drawn again below).
  if (renderer_->inFlight() > 0) collectSubmitted();
  const qreal ratio = devicePixelRatioF();
  const auto scaled = [ratio](int v) { return int(std::lround(v * ratio)); };
  std::vector<render::FrameView> drawnViews = views();
  for (render::FrameView& view : drawnViews)
    view.area = {scaled(view.area.x), scaled(view.area.y), scaled(view.area.width),
                 scaled(view.area.height)};
  const std::vector<render::Scene> scenes = paneScenes();
  auto submitted = renderer_->submit(scenes, drawnViews, scaled(width()), scaled(height()));
  if (!submitted) {
    glError_ = QString::fromStdString(submitted.error().text());
    return;
  }
  if (!pipelined_) collectSubmitted();
}

void SceneWidget::paintEvent(QPaintEvent*) {
  const bool fresh = stale_;
  if (fresh) drawFrame();
  QPainter painter(this);
  if (!glError_.isEmpty()) {
    painter.fillRect(rect(), QColor(0x2b, 0x2e, 0x33));
    painter.setPen(QColor(0xff, 0x90, 0x90));
    painter.drawText(rect().adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("The 3D view cannot draw: %1").arg(glError_));
    return;
  }
  painter.drawImage(QPoint(0, 0), frameImage_);
  paintAnnotationLabels(painter);
  if (fresh) emit frameDrawn();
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
  redraw();
}

void SceneWidget::wheelEvent(QWheelEvent* event) {
  adjustment_.zoom *= std::pow(kZoomPerNotch, event->angleDelta().y() / 120.0f);
  redraw();
  event->accept();
}

} // namespace twh::studio
