#include "app/studio/timeline/TimelineScale.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace twh::studio {

TimelineScale TimelineScale::fitting(double durationSeconds, double width) {
  TimelineScale scale;
  if (durationSeconds > 0.0 && width > 0.0)
    scale.pixelsPerSecond =
        std::clamp(width / durationSeconds, kMinPixelsPerSecond, kMaxPixelsPerSecond);
  return scale.clamped(durationSeconds, width);
}

TimelineScale TimelineScale::zoomed(double factor, double anchorX, double durationSeconds,
                                    double width) const {
  const double anchorTime = timeAt(anchorX);
  TimelineScale scale;
  scale.pixelsPerSecond =
      std::clamp(pixelsPerSecond * factor, kMinPixelsPerSecond, kMaxPixelsPerSecond);
  scale.startSeconds = anchorTime - anchorX / scale.pixelsPerSecond;
  return scale.clamped(durationSeconds, width);
}

TimelineScale TimelineScale::clamped(double durationSeconds, double width) const {
  TimelineScale scale = *this;
  const double latest = std::max(0.0, durationSeconds - visibleSeconds(width));
  scale.startSeconds = std::clamp(startSeconds, 0.0, latest);
  return scale;
}

double rulerStepSeconds(double pixelsPerSecond, double minPixels) {
  const double wanted = minPixels / pixelsPerSecond;
  if (wanted > 10.0) {
    constexpr std::array kLong = {15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0};
    for (double step : kLong)
      if (step >= wanted) return step;
    return std::ceil(wanted / 3600.0) * 3600.0;
  }
  const double decade = std::pow(10.0, std::floor(std::log10(wanted)));
  for (double mantissa : {1.0, 2.0, 5.0, 10.0})
    if (mantissa * decade >= wanted * (1.0 - 1e-9)) return mantissa * decade;
  return 10.0 * decade;
}

} // namespace twh::studio
