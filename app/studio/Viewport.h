#pragma once

#include "app/studio/LoadedTake.h"
#include "app/studio/ModelOverlay.h"
#include "render/CameraPresets.h"
#include "render/Scene.h"
#include "render/SceneRenderer.h"

#include <QOpenGLWidget>
#include <QPoint>
#include <cstdint>
#include <memory>

namespace twh::studio {

/// The 3D view: the take's character at the current frame, drawn by the render library's
/// SceneRenderer. Left drag orbits, right or middle drag pans, the wheel zooms; presets
/// frame the character (front, side, top, hands, follow). GL objects are released when the
/// widget's context goes away (a dock re-parented gets a new context) and made again on
/// the next initializeGL. A failure to set up GL is shown in the view, never thrown.
class Viewport : public QOpenGLWidget {
  Q_OBJECT

public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  /// Shows a take (null clears the view) and frames it with the current preset.
  void setTake(std::shared_ptr<const LoadedTake> take);
  const render::Camera& camera() const { return camera_; }
  render::CameraPreset preset() const { return preset_; }
  const render::Scene& scene() const { return scene_; }
  /// Models' hands drawn as ghosts over the character (empty: none).
  void setGhosts(std::vector<ModelMotion> ghosts);
  /// Compare mode: one pane per motion in a 2x2 grid (at most four), each labelled, all
  /// through the same camera at the same frame; empty goes back to the single view.
  void setComparePanes(std::vector<ModelMotion> panes);
  const std::vector<ModelMotion>& comparePanes() const { return compare_; }
  /// The GL set-up error, empty when drawing works.
  QString glError() const { return glError_; }

public slots:
  void setFrame(std::int64_t frame);
  void setPreset(render::CameraPreset preset);
  void setDrawMode(render::DrawMode mode);

protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

private:
  void releaseGL();
  float aspect() const;

  std::shared_ptr<const LoadedTake> take_;
  std::unique_ptr<render::SceneRenderer> renderer_;
  render::Scene scene_;
  render::Camera camera_;
  render::CameraPreset preset_ = render::CameraPreset::Front;
  std::int64_t frame_ = 0;
  std::vector<ModelMotion> ghosts_;
  std::vector<ModelMotion> compare_;
  QPoint lastMouse_;
  QString glError_;
};

} // namespace twh::studio
