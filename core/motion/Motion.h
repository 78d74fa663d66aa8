#pragma once

#include "core/HugePageAllocator.h"
#include "core/motion/Skeleton.h"

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace twh {

/// A skeleton and its animation: frameCount rows of skeleton.channelCount values (degrees
/// for rotations, file units for positions), stored flat and row-major. Values are
/// doubles so that a file written back reproduces what was read.
struct Motion {
  Skeleton skeleton;
  double frameTime = 1.0 / 90.0; ///< seconds per frame, > 0
  std::size_t frameCount = 0;
  std::vector<double, HugePageAllocator<double>> values;

  /// The frame rate that all time arithmetic uses. Files print Frame Time with 6 or 7
  /// digits (0.0111111 is 90.00009 fps), so a rate within 0.01 fps of a whole number is
  /// taken as that number; otherwise 1 / frameTime.
  double fps() const {
    const double raw = 1.0 / frameTime;
    const double whole = std::round(raw);
    return std::abs(raw - whole) < 0.01 ? whole : raw;
  }
  /// The span the frames cover: frameCount / fps() (600 s for 54,000 frames at 90 fps).
  double durationSeconds() const { return double(frameCount) / fps(); }
  /// Time of frame f: f / fps().
  double frameTimeAt(std::size_t f) const { return double(f) / fps(); }
  std::span<const double> frame(std::size_t f) const {
    return {values.data() + f * skeleton.channelCount, skeleton.channelCount};
  }
  std::span<double> frame(std::size_t f) {
    return {values.data() + f * skeleton.channelCount, skeleton.channelCount};
  }
};

} // namespace twh
