#pragma once

#include "app/studio/timeline/WaveformPyramid.h"
#include "core/Error.h"
#include "core/audio/Audio.h"
#include "core/features/FeatureTrack.h"
#include "core/motion/FingerDetection.h"
#include "core/motion/Motion.h"
#include "core/takes/TakeScanner.h"
#include "core/takes/Transcript.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace twh::studio {

/// The files of one participant to open: a BVH and, when known, its audio and transcript.
struct TakeFiles {
  std::string name; ///< shown in the title bar; the BVH's stem when empty
  std::filesystem::path bvh;
  std::optional<std::filesystem::path> wav;
  std::optional<std::filesystem::path> tsv;
  /// The other participant of a dyadic take, drawn beside the first; none for one person.
  std::optional<std::filesystem::path> partnerBvh;
  /// A roles file for the take's skeleton (`--roles`); else `<bvh>.roles.json` if it exists.
  std::optional<std::filesystem::path> roles;
  /// What a scan read of the fingers from the file name or metadata.csv; loadTake reads the
  /// file name when this is Unknown.
  FingerCapture namedFingers = FingerCapture::Unknown;
};

/// Everything the studio shows of an open take, immutable once loaded and shared between
/// the panels and the audio clock. Audio, features and transcript are optional: a take
/// whose WAV fails to load still opens, with the reason in `warnings`.
struct LoadedTake {
  TakeFiles files;
  Motion motion;
  SkeletonRoles roles;  ///< what each joint of motion.skeleton is
  double floor = 0.0;   ///< ground height from the feet over the take (groundHeight)
  FingerStatus fingers; ///< what the motion's finger channels do
  std::shared_ptr<const Audio> audio;
  std::optional<FeatureTrack> features; ///< 100 frames a second, from the audio
  WaveformPyramid waveform;             ///< over audio->samples
  std::vector<TranscriptWord> words;
  std::optional<Motion> partner; ///< the other participant's motion (files.partnerBvh)
  SkeletonRoles partnerRoles;
  double partnerFloor = 0.0;
  std::vector<std::string> warnings;

  /// The longer of the motion and the audio.
  double durationSeconds() const;
};

/// Reports a stage and its percentage (0-100); returns false to cancel the load.
using LoadProgress = std::function<bool(int percent, const std::string& stage)>;

/// Reads the BVH, audio and transcript, extracts the features and builds the waveform
/// pyramid, reporting each stage. Refuses a BVH readBvh refuses (with its message), a roles
/// file loadJointRoles refuses, and a cancelled load (message "cancelled"); problems with the
/// audio, the transcript or the partner's BVH become warnings.
Result<std::shared_ptr<const LoadedTake>> loadTake(const TakeFiles& files,
                                                   const LoadProgress& progress);

} // namespace twh::studio
