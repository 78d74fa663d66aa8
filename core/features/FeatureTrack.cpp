#include "core/features/FeatureTrack.h"

#include <cassert>

namespace twh {

std::vector<float> smoothSma3(std::span<const float> values) {
  const std::size_t n = values.size();
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float before = values[i == 0 ? 0 : i - 1];
    const float after = values[i + 1 == n ? i : i + 1];
    out[i] = (before + values[i] + after) / 3.0f;
  }
  return out;
}

FeatureTrack resampleTrack(const FeatureTrack& track, int framesPerSecond) {
  assert(framesPerSecond > 0);
  FeatureTrack out;
  out.period = {1, framesPerSecond};
  const std::size_t n = track.size();
  if (n == 0) return out;

  // Source frame i starts at i * num / den s and falls in target frame floor(i * num * fps / den).
  const std::int64_t num = track.period.numerator * framesPerSecond;
  const std::int64_t den = track.period.denominator;
  auto target = [&](std::size_t i) { return std::size_t(std::int64_t(i) * num / den); };
  const std::size_t frames = target(n - 1) + 1;

  const std::span<const float> columns[] = {track.loudness, track.alphaRatio, track.loudnessSma3,
                                            track.alphaRatioSma3};
  std::vector<float>* outColumns[] = {&out.loudness, &out.alphaRatio, &out.loudnessSma3,
                                      &out.alphaRatioSma3};
  for (std::size_t c = 0; c < 4; ++c) {
    std::vector<float>& dst = *outColumns[c];
    dst.resize(frames);
    std::size_t i = 0;
    for (std::size_t j = 0; j < frames; ++j) {
      double sum = 0.0;
      std::size_t count = 0;
      for (; i < n && target(i) == j; ++i, ++count)
        sum += columns[c][i];
      dst[j] = count > 0 ? float(sum / double(count)) : columns[c][i - 1];
    }
  }
  return out;
}

} // namespace twh
