#include "app/export/ClipScenes.h"

#include "core/motion/ForwardKinematics.h"
#include "core/motion/Resample.h"
#include "render/CameraPresets.h"
#include "render/ImportedCharacter.h"

#include <algorithm>

namespace twh::exporter {
namespace {

/// Poses of the take the fixed cameras frame: enough to cover where the body goes.
constexpr std::size_t kFramingPoses = 24;

render::Layout renderLayout(ExportLayout layout) {
  return layout == ExportLayout::Grid ? render::Layout::Grid : render::Layout::Single;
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
  out.layout_ = renderLayout(settings.layout);
  const bool gridOfCameras = settings.layout == ExportLayout::Grid && input.models.empty();
  if (gridOfCameras)
    out.presets_ = {render::CameraPreset::Front, render::CameraPreset::Side,
                    render::CameraPreset::Top, render::CameraPreset::Hands};
  else
    out.presets_.assign(std::size_t(render::paneCount(out.layout_)), settings.camera);
  out.labels_.assign(out.presets_.size(), "");
  if (settings.burnIn && settings.layout == ExportLayout::Grid) {
    for (std::size_t i = 0; i < out.presets_.size(); ++i)
      out.labels_[i] = gridOfCameras              ? std::string(cameraPresetName(out.presets_[i]))
                       : i == 0                   ? "captured"
                       : i <= input.models.size() ? input.models[i - 1].label
                                                  : "";
  }
  out.panes_ = render::layoutPanes(out.layout_, settings.width, settings.height);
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
  render::Scene framing;
  const std::size_t step = std::max<std::size_t>(1, range.frames / kFramingPoses);
  for (std::size_t f = 0; f < range.frames; f += step)
    framing.characters.push_back({out.mesh_, worldPose(out.take_, f), {}, {}});
  for (std::size_t i = 0; i < out.presets_.size(); ++i)
    out.fixedCameras_.push_back(render::presetCamera(
        out.presets_[i], framing, float(out.panes_[i].width) / float(out.panes_[i].height)));
  return out;
}

std::vector<render::Scene> ClipScenes::scenesAt(std::size_t index) const {
  render::Scene captured;
  captured.floor = floor_;
  captured.characters.push_back({mesh_, worldPose(take_, index), render::kBodyColours[0], {}});
  if (exportLayout_ == ExportLayout::Overlay)
    for (std::size_t m = 0; m < models_.size(); ++m)
      captured.characters.front().ghosts.push_back(
          {worldPose(models_[m], index), render::kGhostColours[m % render::kGhostColours.size()],
           modelLabels_[m]});
  std::vector<render::Scene> scenes{std::move(captured)};
  if (exportLayout_ != ExportLayout::Grid || models_.empty()) return scenes;
  scenes.resize(presets_.size());
  for (render::Scene& scene : scenes)
    scene.floor = floor_;
  for (std::size_t m = 0; m < models_.size(); ++m)
    scenes[m + 1].characters.push_back(
        {mesh_, worldPose(models_[m], index), render::kBodyColours[1], {}});
  return scenes;
}

void ClipScenes::frame(std::size_t index, std::vector<render::Scene>& scenes,
                       std::vector<render::SceneView>& views) const {
  scenes = scenesAt(index);
  views.clear();
  for (std::size_t i = 0; i < presets_.size(); ++i) {
    const render::Camera camera =
        presets_[i] == render::CameraPreset::Follow
            ? render::presetCamera(presets_[i], scenes.front(),
                                   float(panes_[i].width) / float(panes_[i].height))
            : fixedCameras_[i];
    views.push_back({camera, labels_[i]});
  }
}

} // namespace twh::exporter
