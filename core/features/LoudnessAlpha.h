#pragma once

#include "core/features/GemapsFraming.h"
#include "core/features/RealFft.h"

#include <array>
#include <span>
#include <vector>

namespace twh {

/// Loudness and alphaRatio of one frame, before smoothing.
struct LoudnessAlphaValue {
  float loudness = 0.0f;   ///< mean of 26 compressed, equal-loudness weighted mel bands
  float alphaRatio = 0.0f; ///< dB, energy 1-5 kHz over energy below 1 kHz
};

/// Computes the eGeMAPS v02 Loudness and alphaRatio of single frames at one sample rate,
/// as openSMILE 3.0.2 does (docs/reference/gemaps.md): symmetric Hamming
/// window, unnormalised FFT power, 26 mel triangles over 20 Hz - min(8 kHz, rate / 2)
/// floored at kBandFloor, equal-loudness weighting, power 0.33, mean; alphaRatio from the
/// same power spectrum. Float arithmetic in openSMILE's order of operations. Every
/// table (window, each FFT bin's bands and weight, the equal-loudness factors, the band
/// limits) is built once here, so analyse() only transforms and sums. One per thread.
class LoudnessAlphaAnalyzer {
public:
  static constexpr int kBands = 26;
  /// Mel band energies below this are raised to it before weighting (openSMILE's floor),
  /// so digital silence has a finite Loudness (1.033966e-3 at 16 kHz and above).
  static constexpr float kBandFloor = 9.3e-10f;
  /// Energy above 1 kHz at or below this makes alphaRatio 10*log10(kAlphaFloor / low).
  static constexpr double kAlphaFloor = 1e-14;

  explicit LoudnessAlphaAnalyzer(const GemapsFraming& framing);

  const GemapsFraming& framing() const { return framing_; }
  /// Values of one frame; frame.size() must be framing().frameLength (a programming error
  /// otherwise). Samples are floats in [-1, 1] as AudioReader gives them.
  LoudnessAlphaValue analyse(std::span<const float> frame);

private:
  GemapsFraming framing_;
  RealFft fft_;
  std::vector<float> window_;
  std::vector<float> power_;
  // Bins (melFirstBin_, melEndBin_) feed the mel bands: bin k adds melWeight_[k] of its
  // power to band melLowerBand_[k] (when >= 0) and the rest to the band above it (when
  // below kBands).
  int melFirstBin_ = 0;
  int melEndBin_ = 0;
  std::vector<int> melLowerBand_;
  std::vector<float> melWeight_;
  std::array<float, kBands> equalLoudness_{};
  // Bins [0, alphaSplitBin_) are below 1 kHz; [alphaSplitBin_, alphaEndBin_) are 1-5 kHz.
  int alphaSplitBin_ = 0;
  int alphaEndBin_ = 0;
};

} // namespace twh
