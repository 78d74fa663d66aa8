#include "app/studio/timeline/WaveformPyramid.h"

#include <algorithm>

namespace twh::studio {

void SampleRange::include(float lo, float hi) {
  if (empty) {
    min = lo;
    max = hi;
    empty = false;
    return;
  }
  min = std::min(min, lo);
  max = std::max(max, hi);
}

WaveformPyramid::WaveformPyramid(std::span<const float> samples) : samples_(samples) {
  const std::int64_t count = sampleCount();
  if (count < kFinestBlock) return;

  Level finest{kFinestBlock, {}, {}};
  const std::int64_t blocks = count / kFinestBlock;
  finest.min.resize(std::size_t(blocks));
  finest.max.resize(std::size_t(blocks));
  for (std::int64_t b = 0; b < blocks; ++b) {
    const auto first = samples.begin() + b * kFinestBlock;
    const auto [lo, hi] = std::minmax_element(first, first + kFinestBlock);
    finest.min[std::size_t(b)] = *lo;
    finest.max[std::size_t(b)] = *hi;
  }
  levels_.push_back(std::move(finest));

  while (levels_.back().min.size() >= 2) {
    const Level& below = levels_.back();
    Level level{below.blockSize * 2, {}, {}};
    const std::size_t size = below.min.size() / 2;
    level.min.resize(size);
    level.max.resize(size);
    for (std::size_t b = 0; b < size; ++b) {
      level.min[b] = std::min(below.min[2 * b], below.min[2 * b + 1]);
      level.max[b] = std::max(below.max[2 * b], below.max[2 * b + 1]);
    }
    levels_.push_back(std::move(level));
  }
}

SampleRange WaveformPyramid::range(std::int64_t first, std::int64_t end) const {
  SampleRange out;
  first = std::max<std::int64_t>(first, 0);
  end = std::min(end, sampleCount());
  if (first >= end) return out;
  addRange(int(levels_.size()) - 1, first, end, out);
  return out;
}

// Whole blocks of `level` inside [first, end) come from its summaries; the two partial
// ends (each shorter than one block) go to the level below, and below level 0 to the
// samples themselves.
void WaveformPyramid::addRange(int level, std::int64_t first, std::int64_t end,
                               SampleRange& out) const {
  if (first >= end) return;
  if (level < 0) {
    const auto begin = samples_.begin() + first;
    const auto [lo, hi] = std::minmax_element(begin, samples_.begin() + end);
    out.include(*lo, *hi);
    return;
  }
  const Level& summary = levels_[std::size_t(level)];
  const std::int64_t size = summary.blockSize;
  const std::int64_t blocks = std::int64_t(summary.min.size());
  const std::int64_t firstBlock = (first + size - 1) / size;
  const std::int64_t endBlock = std::min(end / size, blocks);
  if (firstBlock >= endBlock) {
    addRange(level - 1, first, end, out);
    return;
  }
  for (std::int64_t b = firstBlock; b < endBlock; ++b)
    out.include(summary.min[std::size_t(b)], summary.max[std::size_t(b)]);
  addRange(level - 1, first, firstBlock * size, out);
  addRange(level - 1, endBlock * size, end, out);
}

} // namespace twh::studio
