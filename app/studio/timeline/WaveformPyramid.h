#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace twh::studio {

/// The lowest and highest sample of a stretch of audio; empty() when it held no sample.
struct SampleRange {
  float min = 0.0f;
  float max = 0.0f;
  bool empty = true;

  void include(float lo, float hi);
};

/// Min/max summaries of mono samples at block sizes 16, 32, 64, ... (each level halves the
/// one below), so that the waveform of any span is exact and costs O(levels) whatever the
/// zoom: a 10-minute take at 48 kHz has 21 levels and ~3.6 M summaries (about 1/8 of the
/// samples' memory). Keeps a copy of nothing: the samples must outlive the pyramid.
class WaveformPyramid {
public:
  static constexpr std::int64_t kFinestBlock = 16;

  WaveformPyramid() = default;
  explicit WaveformPyramid(std::span<const float> samples);

  std::int64_t sampleCount() const { return std::int64_t(samples_.size()); }
  std::size_t levelCount() const { return levels_.size(); }

  /// Exact min and max of samples [first, end), clamped to the audio; empty when the
  /// clamped span holds no sample.
  SampleRange range(std::int64_t first, std::int64_t end) const;

private:
  struct Level {
    std::int64_t blockSize = 0;
    std::vector<float> min;
    std::vector<float> max;
  };
  void addRange(int level, std::int64_t first, std::int64_t end, SampleRange& out) const;

  std::span<const float> samples_;
  std::vector<Level> levels_; ///< finest first
};

} // namespace twh::studio
