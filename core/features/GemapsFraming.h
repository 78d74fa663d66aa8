#pragma once

#include "core/Error.h"

#include <cstdint>

namespace twh {

/// The exact spacing of a track's frames: frame i starts at i * numerator / denominator
/// seconds. Integers, so that resampling decides exactly which frames share an interval.
struct FramePeriod {
  std::int64_t numerator = 1;
  std::int64_t denominator = 100;

  double seconds() const { return double(numerator) / double(denominator); }
  double timeOf(std::int64_t frame) const {
    return double(frame * numerator) / double(denominator);
  }
};

/// GeMAPS framing at one sample rate: 20 ms frames every 10 ms, both rounded to whole
/// samples with halves away from zero (441 and 221 samples at 22.05 kHz), and an
/// unnormalised FFT of the smallest power of two that holds a frame.
struct GemapsFraming {
  int sampleRate = 0;
  int frameLength = 0; ///< L = round(0.020 * rate) samples
  int frameStep = 0;   ///< S = round(0.010 * rate) samples
  int fftSize = 0;     ///< smallest power of two >= L

  /// The lowest sample rate accepted: below it the 0-2 kHz speech band is not all there.
  static constexpr int kMinSampleRate = 4000;
  /// The highest sample rate accepted (frames stay under 16384 samples).
  static constexpr int kMaxSampleRate = 768000;

  /// Framing for `sampleRate`; refuses rates outside [kMinSampleRate, kMaxSampleRate].
  static Result<GemapsFraming> forSampleRate(int sampleRate);

  /// Complete frames in `samples` samples, floor((samples - L) / S) + 1, or 0 when there
  /// is not even one frame (a partial frame at the end is dropped, as openSMILE does).
  std::int64_t frameCount(std::int64_t samples) const;
  /// Frame i starts at sample i * S, i.e. at i * S / rate seconds.
  FramePeriod period() const { return {frameStep, sampleRate}; }
  /// Width of one FFT bin in Hz: rate / fftSize.
  double binHz() const { return double(sampleRate) / double(fftSize); }
};

} // namespace twh
