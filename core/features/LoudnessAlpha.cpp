#include "core/features/LoudnessAlpha.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace twh {

namespace {

constexpr double kMelLowHz = 20.0;
constexpr double kMelHighHz = 8000.0;
constexpr double kAlphaSplitHz = 1000.0;
constexpr double kAlphaHighHz = 5000.0;
constexpr double kCompression = 0.33;

double hzToMel(double hz) {
  return 1127.0 * std::log(1.0 + hz / 700.0);
}
double melToHz(double mel) {
  return 700.0 * (std::exp(mel / 1127.0) - 1.0);
}

// Hermansky's equal-loudness curve as openSMILE writes it (the w^7 + 1.7e31 term included).
double equalLoudnessWeight(double hz) {
  const double w = 2.0 * std::numbers::pi * hz;
  const double w2 = w * w;
  const double c = w2 + 6.3e6;
  return 1e32 * ((w2 + 56.8e6) * w2 * w2) / (c * c * (w2 + 0.38e9) * (w2 * w2 * w2 * w + 1.7e31));
}

} // namespace

LoudnessAlphaAnalyzer::LoudnessAlphaAnalyzer(const GemapsFraming& framing)
    : framing_(framing), fft_(framing.fftSize) {
  const int length = framing.frameLength;
  const int bins = framing.fftSize / 2 + 1;
  const double binHz = framing.binHz();

  window_.resize(std::size_t(length));
  for (int n = 0; n < length; ++n)
    window_[std::size_t(n)] =
        float(0.54 - 0.46 * std::cos(2.0 * std::numbers::pi * n / double(length - 1)));

  // Mel filterbank: 28 equally spaced edges in float, as openSMILE stores them.
  const double highHz = std::min(kMelHighHz, framing.sampleRate / 2.0);
  const float melLow = float(hzToMel(kMelLowHz));
  const float melHigh = float(hzToMel(highHz));
  const float melStep = (melHigh - melLow) / float(kBands + 1);
  std::array<float, kBands + 2> edges{};
  for (int m = 0; m < kBands + 2; ++m)
    edges[std::size_t(m)] = melLow + float(m) * melStep;
  for (int j = 0; j < kBands; ++j)
    equalLoudness_[std::size_t(j)] = float(equalLoudnessWeight(melToHz(edges[std::size_t(j + 1)])));

  melFirstBin_ = std::min(int(std::lround(kMelLowHz / binHz)), bins);
  melEndBin_ = std::min(int(std::lround(highHz / binHz)), bins);
  melLowerBand_.assign(std::size_t(bins), -1);
  melWeight_.assign(std::size_t(bins), 0.0f);
  for (int k = melFirstBin_ + 1; k < melEndBin_; ++k) {
    const float mel = float(hzToMel(k * binHz));
    int m = 1; // first edge at or above the bin; bins lie above edge 0
    while (m < kBands + 1 && edges[std::size_t(m)] < mel)
      ++m;
    melLowerBand_[std::size_t(k)] = m - 2;
    melWeight_[std::size_t(k)] =
        (edges[std::size_t(m)] - mel) / (edges[std::size_t(m)] - edges[std::size_t(m - 1)]);
  }

  alphaSplitBin_ = 0;
  while (alphaSplitBin_ < bins && alphaSplitBin_ * binHz < kAlphaSplitHz)
    ++alphaSplitBin_;
  alphaEndBin_ = alphaSplitBin_;
  while (alphaEndBin_ < bins && alphaEndBin_ * binHz <= kAlphaHighHz)
    ++alphaEndBin_;

  power_.resize(std::size_t(std::max(melEndBin_, alphaEndBin_)));
}

LoudnessAlphaValue LoudnessAlphaAnalyzer::analyse(std::span<const float> frame) {
  assert(frame.size() == window_.size());
  float* in = fft_.input().data();
  for (std::size_t n = 0; n < window_.size(); ++n)
    in[n] = frame[n] * window_[n];
  fft_.powerSpectrum(power_);
  const float* power = power_.data();

  std::array<float, kBands> bands{};
  for (int k = melFirstBin_ + 1; k < melEndBin_; ++k) {
    const int lower = melLowerBand_[std::size_t(k)];
    const float share = float(double(power[k]) * double(melWeight_[std::size_t(k)]));
    if (lower >= 0) bands[std::size_t(lower)] += share;
    if (lower < kBands - 1) bands[std::size_t(lower + 1)] += power[k] - share;
  }
  float loudnessSum = 0.0f;
  for (int j = 0; j < kBands; ++j) {
    const float energy =
        std::max(bands[std::size_t(j)], kBandFloor) * equalLoudness_[std::size_t(j)];
    loudnessSum += float(std::pow(double(energy), kCompression));
  }

  float low = 0.0f;
  float high = 0.0f;
  for (int k = 0; k < alphaSplitBin_; ++k)
    low += power[k];
  for (int k = alphaSplitBin_; k < alphaEndBin_; ++k)
    high += power[k];
  float alpha = 0.0f;
  if (low > 0.0f) {
    alpha = high > kAlphaFloor ? float(10.0 * std::log10(double(high / low)))
                               : float(10.0 * (std::log10(kAlphaFloor) - std::log10(double(low))));
  }
  return {loudnessSum / float(kBands), alpha};
}

} // namespace twh
