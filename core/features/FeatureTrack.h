#pragma once

#include "core/features/GemapsFraming.h"

#include <cstddef>
#include <span>
#include <vector>

namespace twh {

/// Loudness and alphaRatio per frame, raw and smoothed ("_sma3", openSMILE's column
/// meaning), with exact frame timing: frame i starts at period.timeOf(i) seconds. All four
/// columns have the same length.
struct FeatureTrack {
  FramePeriod period;
  std::vector<float> loudness;
  std::vector<float> alphaRatio;
  std::vector<float> loudnessSma3;
  std::vector<float> alphaRatioSma3;

  std::size_t size() const { return loudness.size(); }
  double frameTime(std::size_t frame) const { return period.timeOf(std::int64_t(frame)); }
};

/// openSMILE's 3-frame moving average: y[n] = (x[n-1] + x[n] + x[n+1]) / 3 with the first
/// and last values repeated beyond the ends. Empty input gives empty output.
std::vector<float> smoothSma3(std::span<const float> values);

/// The one resampling rule shared by training and inference, from a track's own rate to
/// `framesPerSecond` (90 for motion, 10 for the models; must be > 0):
/// - target frame j covers [j / fps, (j + 1) / fps) seconds;
/// - a source frame belongs to the target frame whose interval holds its frameTime (its
///   start time, as openSMILE reports it), decided in exact integer arithmetic;
/// - each target value is the arithmetic mean of its source frames, column by column
///   (alphaRatio averaged in dB as it is);
/// - there are floor(lastFrameTime * fps) + 1 target frames, so the last one may average
///   fewer source frames than the others;
/// - a target interval holding no source frame (only when fps exceeds the source rate)
///   repeats the last source frame before it.
/// An empty track gives an empty track.
FeatureTrack resampleTrack(const FeatureTrack& track, int framesPerSecond);

} // namespace twh
