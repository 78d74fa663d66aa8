#include "core/features/LoudnessAlphaExtractor.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace twh {

LoudnessAlphaExtractor::LoudnessAlphaExtractor(const GemapsFraming& framing) : analyzer_(framing) {
  track_.period = framing.period();
}

Result<LoudnessAlphaExtractor> LoudnessAlphaExtractor::create(int sampleRate) {
  auto framing = GemapsFraming::forSampleRate(sampleRate);
  if (!framing) return framing.error();
  return LoudnessAlphaExtractor(*framing);
}

Result<Done> LoudnessAlphaExtractor::push(std::span<const float> samples) {
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (std::isfinite(samples[i])) continue;
    const std::int64_t index = samplesPushed_ + std::int64_t(i);
    char at[32];
    std::snprintf(at, sizeof at, "%.3f", double(index) / framing().sampleRate);
    return Error{"", 0,
                 "audio sample " + std::to_string(index) + " (at " + at +
                     " s) is NaN or infinite; features need finite samples"};
  }
  samplesPushed_ += std::int64_t(samples.size());
  pending_.insert(pending_.end(), samples.begin(), samples.end());

  const std::size_t length = std::size_t(framing().frameLength);
  const std::size_t step = std::size_t(framing().frameStep);
  std::size_t start = 0;
  for (; start + length <= pending_.size(); start += step) {
    const LoudnessAlphaValue value = analyzer_.analyse({pending_.data() + start, length});
    track_.loudness.push_back(value.loudness);
    track_.alphaRatio.push_back(value.alphaRatio);
  }
  pending_.erase(pending_.begin(), pending_.begin() + std::ptrdiff_t(start));
  return Done{};
}

Result<FeatureTrack> LoudnessAlphaExtractor::finish() && {
  if (track_.size() == 0) {
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.1f", 1000.0 * double(samplesPushed_) / framing().sampleRate);
    return Error{"", 0,
                 "audio is " + std::to_string(samplesPushed_) + " samples (" + ms +
                     " ms) long; one 20 ms frame (" + std::to_string(framing().frameLength) +
                     " samples at " + std::to_string(framing().sampleRate) +
                     " Hz) is the least that has features"};
  }
  track_.loudnessSma3 = smoothSma3(track_.loudness);
  track_.alphaRatioSma3 = smoothSma3(track_.alphaRatio);
  return std::move(track_);
}

} // namespace twh
