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
/// posed into one scene per pane, seen through views: cameras fixed over the whole clip so
/// the picture does not shake (framing every pose of it), except those that follow the pose
/// (follow, the hand cameras), computed frame by frame. Pane labels name what a pane shows
/// when burn-in is on (a model's with its finger error over the clip); multi-pane clips keep
/// a band at the bottom for the burn-in, so that it covers no one.
class ClipScenes {
public:
  /// Builds the character mesh and samples the motions; `range` comes from validateExport.
  static Result<ClipScenes> build(const ExportInput& input, const ExportSettings& settings,
                                  const ClipRange& range);

  std::size_t frameCount() const { return take_.frameCount; }
  /// Height in pixels of the burn-in band under the panes (0: none, burn-in in the corners).
  int burnInBand() const { return band_; }

  /// The scenes and views of frame `index` < frameCount().
  void frame(std::size_t index, std::vector<render::Scene>& scenes,
             std::vector<render::FrameView>& views) const;

private:
  /// A pane of the clip: which scene it shows through which preset.
  struct PaneSpec {
    render::Pane area;
    render::CameraPreset preset = render::CameraPreset::Front;
    std::size_t scene = 0;
    std::string label;
    render::Camera fixed; ///< when the preset does not follow the pose
  };

  ClipScenes() = default;
  std::vector<render::Scene> scenesAt(std::size_t index) const;

  ExportLayout exportLayout_ = ExportLayout::Single;
  bool floor_ = true;
  bool referenceGhost_ = true;
  render::CameraOptions cameraOptions_;
  int band_ = 0;
  std::vector<PaneSpec> panes_;
  std::shared_ptr<const render::CharacterMesh> mesh_;
  Motion take_;
  std::vector<Motion> models_;
  std::vector<std::string> modelLabels_;
};

} // namespace twh::exporter
