#pragma once

#include "app/studio/take/LoadedTake.h"
#include "app/studio/view/ModelOverlay.h"
#include "render/CameraPresets.h"
#include "render/DyadPlacement.h"
#include "render/Scene.h"

#include <QImage>
#include <QPoint>
#include <QStringList>
#include <QWidget>
#include <cstdint>
#include <memory>

namespace twh::render {
class OffscreenRenderer;
}

namespace twh::studio {

/// How compare mode lays out its panes (captured first, then each model): each pane both
/// hands (its two halves) or the one hand of a hand camera; rows of panes, one per motion,
/// with the right hand and the left hand side by side; or whole bodies through the camera
/// preset chosen for the single view.
enum class CompareLayout { Hands, HandRows, Bodies };

/// The 3D view: the take's character at the current frame, drawn by the render library's
/// OffscreenRenderer (the path of `twh render` and export) and painted as an image. Left drag
/// orbits, right or middle drag pans, the wheel zooms; presets frame the character (front, side,
/// top, hands, left hand, right hand, follow), and what the mouse did is kept as an adjustment of
/// the preset while presets that follow the pose (follow, the hand cameras) move with it. Hovering
/// names the joint under the cursor (within a few pixels, of either participant) in a tooltip.
/// Drawing follows the screen's device pixel ratio. The widget is a plain raster one: a
/// QOpenGLWidget makes Qt compose the whole window through OpenGL on every frame, which on a
/// software rasteriser costs more than drawing the scene. The renderer's context is made on the
/// first paint; a failure to make it is shown in the view, never thrown.
class SceneWidget : public QWidget {
  Q_OBJECT

public:
  explicit SceneWidget(QWidget* parent = nullptr);
  ~SceneWidget() override;

  /// Shows a take (null clears the view) and frames it with the current preset. A dyadic
  /// take's partner is the second character, placed by render::placePair at frame 0; such a
  /// take opens in the side view rather than the front one, where one person hides the other.
  void setTake(std::shared_ptr<const LoadedTake> take);
  /// The camera of the first view (the only one in a single view through one camera).
  render::Camera camera() const;
  /// Every view drawn, in widget pixels, with the mouse's adjustment applied.
  std::vector<render::FrameView> views() const;
  render::CameraPreset preset() const { return preset_; }
  bool stabilised() const { return options_.stabilised; }
  /// Whether body views (the single view's front, side, top and follow, and compare's
  /// bodies) show both hands in their bottom right corner.
  bool handsInset() const { return handsInset_; }
  /// Whether the mouse has moved the camera away from the preset's.
  bool cameraAdjusted() const { return adjustment_.moved(); }
  const render::Scene& scene() const { return scene_; }
  /// Models' hands drawn as ghosts over the character (empty: none).
  void setGhosts(std::vector<ModelMotion> ghosts);
  /// Compare mode: one pane per motion (at most four; the first is the capture), each
  /// labelled, all through the same cameras at the same frame, framed on the first pane's
  /// character (a partner is left out of the framing); opens in the hand views. Empty goes
  /// back to the single view.
  void setComparePanes(std::vector<ModelMotion> panes);
  const std::vector<ModelMotion>& comparePanes() const { return compare_; }
  CompareLayout compareLayout() const { return compareLayout_; }
  /// Whether each model's pane also shows the captured hands, faint, under the model's.
  bool referenceGhost() const { return referenceGhost_; }
  /// Lines shown in the view's top right corner (the annotation labels under the
  /// playhead, one per tier); empty shows none.
  void setAnnotationLabels(QStringList lines);
  const QStringList& annotationLabels() const { return annotationLabels_; }
  /// The joint under the mouse (empty: none), as last hovered, of either participant.
  QString hoveredJoint() const { return hoveredJoint_; }
  /// Whose joint that is: the index in scene().characters (1: the partner); -1 for none.
  int hoveredCharacter() const { return hoveredCharacter_; }
  /// "vendor, renderer, version" of the view's OpenGL context, empty before it is made.
  QString glDescription() const { return glDescription_; }
  /// The GL set-up or drawing error, empty when drawing works.
  QString glError() const { return glError_; }
  /// The last frame drawn (without the annotation labels), in device pixels.
  const QImage& frameImage() const { return frameImage_; }
  bool pipelined() const { return pipelined_; }

signals:
  /// The mouse moved onto another joint: its name, marked "(partner)" for the partner's
  /// (empty: off every joint).
  void hoveredJointChanged(const QString& label);
  /// A new picture was drawn and shown (not a repaint of the last one).
  void frameDrawn();

public slots:
  void setFrame(std::int64_t frame);
  /// Frames the view with `preset`, forgetting what the mouse did.
  void setPreset(render::CameraPreset preset);
  void setStabilised(bool on);
  void setHandsInset(bool on);
  void setCompareLayout(CompareLayout layout);
  void setReferenceGhost(bool on);
  void setDrawMode(render::DrawMode mode);
  /// While on (during playback), each paint shows the frame drawn at the paint before and
  /// starts drawing the current one, so the rasteriser works while the window paints and
  /// the next tick comes; the picture is one tick behind the clock. Off draws and shows
  /// the current frame in the same paint.
  void setPipelined(bool on);

protected:
  void resizeEvent(QResizeEvent* event) override;
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  /// Marks the picture out of date and schedules a paint.
  void redraw();
  /// The preset's views of every pane at the current frame, before the adjustment.
  std::vector<render::FrameView> presetViews() const;
  /// Computes the views again (after a change of preset, size, panes or, for presets that
  /// follow the pose, frame).
  void reframe();
  /// The scenes of the panes at the current frame, one per pane.
  std::vector<render::Scene> paneScenes() const;
  /// Names the joint nearest widget point `at`, with a tooltip.
  void hoverAt(QPoint at);
  /// Poses the take's character and its partner's at `frame` (each clamped to its motion).
  void poseCharacters(std::int64_t frame);
  /// Draws the current frame into frameImage_ (at the device pixel ratio); pipelined, it
  /// puts the frame submitted before there and submits the current one.
  void drawFrame();
  /// Makes the renderer on first use; false (with glError_ set) when it cannot be made.
  bool ensureRenderer();
  /// The frame submitted last, into frameImage_.
  void collectSubmitted();
  /// The annotation labels in a box at the top right.
  void paintAnnotationLabels(QPainter& painter) const;

  std::shared_ptr<const LoadedTake> take_;
  std::unique_ptr<render::OffscreenRenderer> renderer_;
  QImage frameImage_;
  bool stale_ = true; ///< frameImage_ no longer shows the current state
  bool pipelined_ = false;
  render::Scene scene_;
  render::CameraPreset preset_ = render::CameraPreset::Front;
  render::CameraOptions options_;
  render::CameraAdjustment adjustment_;
  std::vector<render::FrameView> presetViews_;
  std::int64_t frame_ = 0;
  render::DyadPlacement placement_;
  std::vector<ModelMotion> ghosts_;
  std::vector<ModelMotion> compare_;
  CompareLayout compareLayout_ = CompareLayout::Hands;
  bool referenceGhost_ = true;
  bool handsInset_ = false;
  QStringList annotationLabels_;
  QString hoveredJoint_;
  int hoveredCharacter_ = -1;
  QPoint lastMouse_;
  QString glError_;
  QString glDescription_;
};

} // namespace twh::studio
