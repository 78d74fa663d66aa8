#include "app/studio/take/LoadedTake.h"

#include "core/features/ExtractFeatures.h"
#include "core/motion/BvhReader.h"

#include <algorithm>

namespace twh::studio {

double LoadedTake::durationSeconds() const {
  return std::max(motion.durationSeconds(), audio ? audio->durationSeconds() : 0.0);
}

Result<std::shared_ptr<const LoadedTake>> loadTake(const TakeFiles& files,
                                                   const LoadProgress& progress) {
  const Error cancelled{"", 0, "cancelled"};
  auto take = std::make_shared<LoadedTake>();
  take->files = files;
  if (take->files.name.empty()) take->files.name = files.bvh.stem().string();

  if (!progress(0, "Reading motion")) return cancelled;
  BvhReadOptions readOptions;
  readOptions.threads = 1; // leaves the other core to the GUI thread
  auto bvh = readBvh(files.bvh, readOptions);
  if (!bvh) return bvh.error();
  take->motion = std::move(bvh->motion);
  take->warnings = std::move(bvh->warnings);
  auto roles = loadJointRoles(take->motion.skeleton, files.bvh.string(),
                              files.roles ? files.roles->string() : "");
  if (!roles) return roles.error();
  take->roles = std::move(roles.value());
  take->floor = groundHeight(take->motion, take->roles);
  take->fingers = detectFingers(take->motion, take->roles);
  if (take->files.namedFingers == FingerCapture::Unknown)
    take->files.namedFingers = fingersFromFileName(files.bvh);
  if (files.partnerBvh) {
    if (!progress(30, "Reading the partner's motion")) return cancelled;
    auto partner = readBvh(*files.partnerBvh, readOptions);
    auto partnerRoles = partner
                            ? loadJointRoles(partner->motion.skeleton, files.partnerBvh->string())
                            : Result<SkeletonRoles>(partner.error());
    if (partnerRoles) {
      take->partner = std::move(partner->motion);
      take->partnerRoles = std::move(partnerRoles.value());
      take->partnerFloor = groundHeight(*take->partner, take->partnerRoles);
    } else {
      take->warnings.push_back("partner not loaded: " + partnerRoles.error().text());
    }
  }

  if (files.wav) {
    if (!progress(45, "Reading audio")) return cancelled;
    auto audio = readAudio(*files.wav);
    if (audio) {
      take->audio = std::make_shared<const Audio>(std::move(audio.value()));
    } else {
      take->warnings.push_back("audio not loaded: " + audio.error().text());
    }
  }
  if (take->audio) {
    if (!progress(60, "Extracting loudness and alpha ratio")) return cancelled;
    auto features = extractFeatures(*take->audio);
    if (features)
      take->features = std::move(features.value());
    else
      take->warnings.push_back("features not extracted: " + features.error().text());
    if (!progress(90, "Building the waveform")) return cancelled;
    take->waveform = WaveformPyramid(take->audio->samples);
  }
  if (files.tsv) {
    if (!progress(95, "Reading the transcript")) return cancelled;
    auto words = readTranscript(*files.tsv);
    if (words) {
      take->words = std::move(words.value());
      std::stable_sort(take->words.begin(), take->words.end(),
                       [](const TranscriptWord& a, const TranscriptWord& b) {
                         return a.startSeconds < b.startSeconds;
                       });
    } else {
      take->warnings.push_back("transcript not loaded: " + words.error().text());
    }
  }
  progress(100, "Loaded");
  return std::shared_ptr<const LoadedTake>(std::move(take));
}

} // namespace twh::studio
