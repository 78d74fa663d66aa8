#include "app/export/ExportSettings.h"

#include "core/motion/BvhReader.h"

#include <cmath>
#include <cstdio>

namespace twh::exporter {
namespace {

std::string seconds(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", value);
  return text;
}

Error settingError(std::string message) {
  return Error{"", 0, std::move(message)};
}

} // namespace

std::optional<ExportLayout> parseExportLayout(std::string_view name) {
  if (name == "single") return ExportLayout::Single;
  if (name == "overlay") return ExportLayout::Overlay;
  if (name == "grid") return ExportLayout::Grid;
  if (name == "compare-hands") return ExportLayout::CompareHands;
  return std::nullopt;
}

std::optional<VideoCodec> parseVideoCodec(std::string_view name) {
  if (name == "h264") return VideoCodec::H264;
  if (name == "mpeg4") return VideoCodec::Mpeg4;
  return std::nullopt;
}

Result<ClipRange> validateExport(const ExportInput& input, const ExportSettings& settings) {
  const Motion& take = input.take;
  if (take.frameCount == 0) return settingError("the take has no frames");
  const double duration = take.durationSeconds();
  const double to = settings.to.value_or(duration);
  if (!std::isfinite(settings.from) || !std::isfinite(to) || settings.from < 0.0 ||
      to > duration + 1e-9 || settings.from >= to)
    return settingError("the range " + seconds(settings.from) + " to " + seconds(to) +
                        " is not within the take (0 to " + seconds(duration) +
                        ", start before end)");
  if (settings.width < kMinWidth || settings.width > kMaxWidth || settings.height < kMinHeight ||
      settings.height > kMaxHeight || settings.width % 2 != 0 || settings.height % 2 != 0)
    return settingError("the size " + std::to_string(settings.width) + "x" +
                        std::to_string(settings.height) +
                        " is not an even size from 640x360 to 1920x1080");
  if (!std::isfinite(settings.fps) || settings.fps <= 0.0 || settings.fps > take.fps() + 1e-9)
    return settingError("the frame rate " + std::to_string(settings.fps) +
                        " is not above 0 and at most the take's " + std::to_string(take.fps()) +
                        " fps");
  if (settings.crf < 0 || settings.crf > 51)
    return settingError("the CRF " + std::to_string(settings.crf) + " is not from 0 to 51");
  if (settings.out.empty() == settings.pngDir.empty())
    return settingError("give either an MP4 file or a PNG folder as the output");
  if (input.models.size() > kMaxModels)
    return settingError(std::to_string(input.models.size()) +
                        " models were given; a clip shows at most 3");
  if (settings.layout == ExportLayout::Overlay && input.models.empty())
    return settingError("the overlay layout needs at least one model");
  if (settings.layout == ExportLayout::CompareHands && input.models.empty())
    return settingError("the compare-hands layout needs at least one model");
  if (settings.handsInset && settings.layout == ExportLayout::CompareHands)
    return settingError("the hands inset is for body views; compare-hands shows hands already");
  if (settings.burnInAnnotations && !input.annotations)
    return settingError("the annotation burn-in needs the take's annotations");
  for (const LabelledMotion& model : input.models) {
    if (model.motion.skeleton.names != take.skeleton.names)
      return Error{model.label, 0, "its joints differ from the take's"};
    if (model.motion.frameCount == 0) return Error{model.label, 0, "it has no frames"};
  }
  ClipRange range;
  range.from = settings.from;
  range.fps = settings.fps;
  range.frames = std::size_t(std::floor((to - settings.from) * settings.fps + 1e-6));
  if (range.frames == 0)
    return settingError("the range " + seconds(settings.from) + " to " + seconds(to) +
                        " is shorter than one frame at " + std::to_string(settings.fps) + " fps");
  return range;
}

Result<ExportInput> loadExportInput(const std::filesystem::path& bvh,
                                    const std::filesystem::path& wav,
                                    const std::vector<std::filesystem::path>& models,
                                    const std::filesystem::path& rolesFile) {
  ExportInput input;
  auto take = readBvh(bvh);
  if (!take) return take.error();
  input.take = std::move(take->motion);
  auto roles = loadJointRoles(input.take.skeleton, bvh.string(), rolesFile.string());
  if (!roles) return roles.error();
  input.roles = std::move(roles.value());
  input.floor = groundHeight(input.take, input.roles);
  input.takeName = bvh.stem().string();
  if (!wav.empty()) {
    auto audio = readAudio(wav);
    if (!audio) return audio.error();
    input.audio = std::move(audio.value());
  }
  for (const std::filesystem::path& path : models) {
    auto model = readBvh(path);
    if (!model) return model.error();
    if (model->motion.skeleton.names != input.take.skeleton.names)
      return Error{path.string(), 0, "its joints differ from " + bvh.string() + "'s"};
    input.models.push_back({path.stem().string(), std::move(model->motion)});
  }
  return input;
}

} // namespace twh::exporter
