#include "app/export/ClipScenes.h"

#include "app/export/BurnIn.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/Resample.h"
#include "core/synthesis/FingerMetrics.h"
#include "render/CameraPresets.h"
#include "render/ImportedCharacter.h"

#include <algorithm>
#include <array>
#include <cstdio>

namespace twh::exporter {
namespace {

/// Poses of the take the fixed cameras frame: enough to cover where the body goes.
constexpr std::size_t kFramingPoses = 24;

/// "tcn-small, 7.3 deg over the clip": what tells a model's pane apart.
std::string modelPaneLabel(const std::string& label, const Motion& model, const Motion& take) {
  const auto error = fingerAngleErrorDegrees(model, take);
  if (!error) return label;
  char text[64];
  std::snprintf(text, sizeof text, ", %.1f deg over the clip", error.value());
  return label + text;
}

} // namespace

Motion sampleClip(const Motion& motion, const ClipRange& range) {
  Motion out;
  out.skeleton = motion.skeleton;
  out.frameTime = 1.0 / range.fps;
  out.frameCount = range.frames;
  out.values.resize(range.frames * motion.skeleton.channelCount);
  for (std::size_t i = 0; i < range.frames; ++i)
    sampleMotionAt(motion, range.timeOf(i), out.frame(i));
  return out;
}

Result<ClipScenes> ClipScenes::build(const ExportInput& input, const ExportSettings& settings,
                                     const ClipRange& range) {
  ClipScenes out;
  out.exportLayout_ = settings.layout;
  out.floor_ = settings.floor;
  out.referenceGhost_ = settings.referenceGhost;
  out.cameraOptions_ = settings.cameraOptions;
  if (!settings.character.empty()) {
    auto mesh =
        render::importCharacter(settings.character, input.take.skeleton, input.roles, input.floor);
    if (!mesh) return mesh.error();
    out.mesh_ = mesh.value();
  } else {
    auto mesh = render::CharacterMesh::build(input.take.skeleton, input.roles, input.floor);
    if (!mesh) return Error{input.takeName, 0, mesh.error().message};
    out.mesh_ = mesh.value();
  }
  out.take_ = sampleClip(input.take, range);
  for (const LabelledMotion& model : input.models) {
    out.models_.push_back(sampleClip(model.motion, range));
    out.modelLabels_.push_back(model.label);
  }

  const bool grid = settings.layout == ExportLayout::Grid;
  const bool compareHands = settings.layout == ExportLayout::CompareHands;
  const bool gridOfCameras = grid && input.models.empty();
  const std::size_t count = gridOfCameras ? 4 : grid || compareHands ? 1 + input.models.size() : 1;
  out.band_ = settings.burnIn && count > 1 ? burnInBandHeight(settings.height) : 0;
  const int height = settings.height - out.band_;
  const std::vector<render::Pane> areas =
      count == 1   ? render::gridPanes(1, 1, settings.width, height)
      : count == 2 ? render::gridPanes(1, 2, settings.width, height)
                   : render::gridPanes(2, 2, settings.width, height);
  const bool oneHand = settings.camera == render::CameraPreset::LeftHand ||
                       settings.camera == render::CameraPreset::RightHand;
  for (std::size_t i = 0; i < count; ++i) {
    PaneSpec pane;
    pane.area = areas[i];
    pane.scene = gridOfCameras ? 0 : i;
    pane.preset = gridOfCameras
                      ? std::array{render::CameraPreset::Front, render::CameraPreset::Side,
                                   render::CameraPreset::Top, render::CameraPreset::Hands}[i]
                  : compareHands ? (oneHand ? settings.camera : render::CameraPreset::Hands)
                                 : settings.camera;
    if (settings.burnIn && count > 1)
      pane.label = gridOfCameras ? std::string(cameraPresetName(pane.preset))
                   : i == 0
                       ? "captured"
                       : modelPaneLabel(out.modelLabels_[i - 1], out.models_[i - 1], out.take_);
    out.panes_.push_back(std::move(pane));
  }
  if (settings.handsInset)
    for (std::size_t i = 0; i < count; ++i)
      out.panes_.push_back(
          {render::insetPane(areas[i]), render::CameraPreset::Hands, out.panes_[i].scene, "", {}});

  render::Scene framing;
  const std::size_t step = std::max<std::size_t>(1, range.frames / kFramingPoses);
  for (std::size_t f = 0; f < range.frames; f += step)
    framing.characters.push_back({out.mesh_, worldPose(out.take_, f), {}, {}});
  for (PaneSpec& pane : out.panes_)
    if (!render::followsPose(pane.preset))
      pane.fixed = render::presetCamera(pane.preset, framing,
                                        float(pane.area.width) / float(pane.area.height));
  return out;
}

std::vector<render::Scene> ClipScenes::scenesAt(std::size_t index) const {
  render::Scene captured;
  captured.floor = floor_;
  std::vector<Transform> takePose = worldPose(take_, index);
  captured.characters.push_back({mesh_, takePose, render::kBodyColours[0], {}});
  if (exportLayout_ == ExportLayout::Overlay)
    for (std::size_t m = 0; m < models_.size(); ++m)
      captured.characters.front().ghosts.push_back(
          {worldPose(models_[m], index), render::kGhostColours[m % render::kGhostColours.size()],
           modelLabels_[m]});
  std::vector<render::Scene> scenes{std::move(captured)};
  if (exportLayout_ != ExportLayout::Grid && exportLayout_ != ExportLayout::CompareHands)
    return scenes;
  for (std::size_t m = 0; m < models_.size(); ++m) {
    render::Scene scene;
    scene.floor = floor_;
    // The same body colour as the capture's, as in the studio: only the fingers differ.
    scene.characters.push_back({mesh_, worldPose(models_[m], index), render::kBodyColours[0], {}});
    if (referenceGhost_)
      scene.characters.front().ghosts.push_back(
          {takePose, render::kReferenceGhostColour, "captured", render::kReferenceGhostOpacity});
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

void ClipScenes::frame(std::size_t index, std::vector<render::Scene>& scenes,
                       std::vector<render::FrameView>& views) const {
  scenes = scenesAt(index);
  views.clear();
  for (const PaneSpec& pane : panes_) {
    const std::size_t scene = std::min(pane.scene, scenes.size() - 1);
    if (!render::followsPose(pane.preset)) {
      views.push_back({pane.area, pane.fixed, pane.label, scene});
      continue;
    }
    // Each pane's hand cameras follow the captured hands, so that all panes stay in step.
    for (render::FrameView view :
         render::presetViews(pane.preset, scenes.front(), pane.area, cameraOptions_, pane.label)) {
      view.scene = scene;
      views.push_back(std::move(view));
    }
  }
}

} // namespace twh::exporter
