#pragma once

#include "core/Error.h"
#include "core/features/FeatureTrack.h"
#include "core/features/LoudnessAlpha.h"

#include <cstdint>
#include <span>
#include <vector>

namespace twh {

/// Streaming GeMAPS extraction: push mono samples in chunks of any size; each frame is
/// analysed as soon as it is complete, so memory stays at one chunk plus the track,
/// however long the audio. Results do not depend on how the samples were chunked.
class LoudnessAlphaExtractor {
public:
  /// An extractor for audio at `sampleRate`; refuses rates GemapsFraming refuses.
  static Result<LoudnessAlphaExtractor> create(int sampleRate);

  const GemapsFraming& framing() const { return analyzer_.framing(); }
  /// Adds samples and analyses the frames they complete. Refuses a chunk holding a NaN or
  /// infinite sample (naming its index and time) and then adds none of it.
  Result<Done> push(std::span<const float> samples);
  /// Samples accepted so far.
  std::int64_t samplesPushed() const { return samplesPushed_; }
  /// The track of all complete frames with its _sma3 columns (a partial frame at the end
  /// is dropped); the extractor is used up. Refuses audio shorter than one 20 ms frame.
  Result<FeatureTrack> finish() &&;

private:
  explicit LoudnessAlphaExtractor(const GemapsFraming& framing);

  LoudnessAlphaAnalyzer analyzer_;
  std::vector<float> pending_; // samples from the start of the next frame on
  std::int64_t samplesPushed_ = 0;
  FeatureTrack track_;
};

} // namespace twh
