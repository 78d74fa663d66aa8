#pragma once

#include "app/export/ExportSettings.h"
#include "render/CharacterMesh.h"
#include "render/Layout.h"
#include "render/Scene.h"

#include <memory>
#include <vector>

namespace twh::exporter {

/// The samples of a motion at a clip's frame times (slerped between captured frames):
/// frame i of the result is the motion at range.timeOf(i), at the clip's rate.
Motion sampleClip(const Motion& motion, const ClipRange& range);

/// What every frame of a clip shows: the take and the models sampled at the frame times,
/// posed into one scene per pane (or one shared scene), with cameras fixed over the whole
/// clip so the picture does not shake (framing every pose of it), except `follow`, which
/// tracks the hips frame by frame. Pane labels name what a pane shows when burn-in is on.
class ClipScenes {
public:
  /// Builds the character mesh and samples the motions; `range` comes from validateExport.
  static Result<ClipScenes> build(const ExportInput& input, const ExportSettings& settings,
                                  const ClipRange& range);

  render::Layout layout() const { return layout_; }
  std::size_t frameCount() const { return take_.frameCount; }

  /// The scenes (one per pane, or one for all) and views of frame `index` < frameCount().
  void frame(std::size_t index, std::vector<render::Scene>& scenes,
             std::vector<render::SceneView>& views) const;

private:
  ClipScenes() = default;
  std::vector<render::Scene> scenesAt(std::size_t index) const;

  ExportLayout exportLayout_ = ExportLayout::Single;
  bool floor_ = true;
  render::Layout layout_ = render::Layout::Single;
  std::vector<render::CameraPreset> presets_;
  std::vector<std::string> labels_;
  std::vector<render::Pane> panes_;
  std::shared_ptr<const render::CharacterMesh> mesh_;
  Motion take_;
  std::vector<Motion> models_;
  std::vector<std::string> modelLabels_;
  std::vector<render::Camera> fixedCameras_;
};

} // namespace twh::exporter
