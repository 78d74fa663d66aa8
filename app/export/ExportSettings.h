#pragma once

#include "core/Error.h"
#include "core/annotations/Annotations.h"
#include "core/audio/Audio.h"
#include "core/motion/JointRoles.h"
#include "core/motion/Motion.h"
#include "render/CameraPresets.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twh::exporter {

/// What a clip shows: the captured take in one view; the take with each model's fingers
/// over it as translucent ghost hands; a 2x2 grid of the take and up to three models,
/// each a whole character (with no model, the take through four cameras); or the same
/// panes through the hand cameras (both hands a pane, unless the camera is one hand's).
enum class ExportLayout { Single, Overlay, Grid, CompareHands };

/// The video codec of an MP4: H.264 (libx264, yuv420p, quality by CRF) or MPEG-4 part 2
/// (libavcodec's mpeg4), which H.264 falls back to when libx264 is missing.
enum class VideoCodec { H264, Mpeg4 };

/// "single", "overlay", "grid", "compare-hands"; nullopt for anything else.
std::optional<ExportLayout> parseExportLayout(std::string_view name);
/// "h264", "mpeg4"; nullopt for anything else.
std::optional<VideoCodec> parseVideoCodec(std::string_view name);

/// Smallest and largest frame sizes an export accepts.
inline constexpr int kMinWidth = 640, kMinHeight = 360, kMaxWidth = 1920, kMaxHeight = 1080;
/// At most this many models: the grid has three panes beside the captured take.
inline constexpr std::size_t kMaxModels = 3;

/// Another motion of the take's skeleton whose fingers a model synthesised, with the label
/// the clip shows for it.
struct LabelledMotion {
  std::string label;
  Motion motion;
};

/// The data a clip is made of, loaded once (the studio has it in memory already).
struct ExportInput {
  std::string takeName; ///< burnt in; the BVH's file stem from the CLI
  Motion take;
  SkeletonRoles roles;        ///< of take.skeleton
  double floor = 0.0;         ///< groundHeight of the take
  std::optional<Audio> audio; ///< the take's speech; none gives a silent clip
  std::vector<LabelledMotion> models;
  std::optional<AnnotationDocument> annotations; ///< the take's tiers, for the label burn-in
};

/// How the clip is made. The range is in seconds of the take; the clip has
/// floor((to - from) * fps) frames, frame i showing the take at from + i / fps.
struct ExportSettings {
  ExportLayout layout = ExportLayout::Single;
  render::CameraPreset camera = render::CameraPreset::Front;
  render::CameraOptions cameraOptions; ///< wrist-stabilised hand cameras
  bool handsInset = false;    ///< both hands in a corner of each body view (not compare-hands)
  bool referenceGhost = true; ///< the captured hands, faint, under each model's in its pane
  double from = 0.0;
  std::optional<double> to; ///< none: the end of the take
  int width = 1280;
  int height = 720;
  double fps = 30.0;
  VideoCodec codec = VideoCodec::H264;
  int crf = 20;     ///< H.264 constant rate factor, 0 (lossless) to 51; MPEG-4 maps it to a qscale
  int samples = 0;  ///< MSAA samples for the OffscreenRenderer the caller creates for it
  bool fxaa = true; ///< FXAA pass of that renderer (on llvmpipe a fraction of MSAA's cost)
  bool burnIn = true;              ///< take name, time code and pane labels painted into the frames
  bool burnInAnnotations = false;  ///< also each tier's current label (needs input.annotations)
  bool floor = true;               ///< the floor with its contact shadow
  std::filesystem::path character; ///< a skinned model (render::importCharacter) drawn instead
                                   ///< of the generated body; empty: the generated one
  std::filesystem::path out;       ///< the MP4 file, written through a temporary and renamed
  std::filesystem::path pngDir;    ///< when set, a PNG sequence into this new folder instead
};

/// The frames of a clip: count frames at `fps` from `from` seconds of the take.
struct ClipRange {
  double from = 0.0;
  double fps = 30.0;
  std::size_t frames = 0;
  double timeOf(std::size_t frame) const { return from + double(frame) / fps; }
  double durationSeconds() const { return double(frames) / fps; }
};

/// Checks the settings against the input before anything is rendered: range within the
/// take, at least one frame, size within 640x360 to 1920x1080 and even (yuv420p), fps
/// above 0 and at most the take's, CRF 0 to 51, an output (MP4 or PNG folder, not both),
/// at most three models whose skeleton matches the take's, overlay with at least one,
/// annotations when their burn-in is asked for.
/// The error says which setting is wrong and what it accepts.
Result<ClipRange> validateExport(const ExportInput& input, const ExportSettings& settings);

/// Loads a take's BVH with its joint roles (`rolesFile`, else `<bvh>.roles.json` if there;
/// empty: none), optional WAV (empty path: none) and model BVHs for an export, naming the
/// file at fault when one does not read.
Result<ExportInput> loadExportInput(const std::filesystem::path& bvh,
                                    const std::filesystem::path& wav,
                                    const std::vector<std::filesystem::path>& models,
                                    const std::filesystem::path& rolesFile = {});

} // namespace twh::exporter
