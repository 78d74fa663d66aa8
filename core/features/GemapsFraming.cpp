#include "core/features/GemapsFraming.h"

#include <string>

namespace twh {

Result<GemapsFraming> GemapsFraming::forSampleRate(int sampleRate) {
  if (sampleRate < kMinSampleRate || sampleRate > kMaxSampleRate)
    return Error{"", 0,
                 "sample rate " + std::to_string(sampleRate) + " Hz is outside the " +
                     std::to_string(kMinSampleRate) + "-" + std::to_string(kMaxSampleRate) +
                     " Hz that GeMAPS features are computed for"};
  GemapsFraming framing;
  framing.sampleRate = sampleRate;
  // round(rate / 50) and round(rate / 100) in integers: exact, halves away from zero.
  framing.frameLength = (sampleRate + 25) / 50;
  framing.frameStep = (sampleRate + 50) / 100;
  framing.fftSize = 1;
  while (framing.fftSize < framing.frameLength)
    framing.fftSize *= 2;
  return framing;
}

std::int64_t GemapsFraming::frameCount(std::int64_t samples) const {
  if (samples < frameLength) return 0;
  return (samples - frameLength) / frameStep + 1;
}

} // namespace twh
