#pragma once

namespace twh::studio {

/// The mapping between time and the horizontal pixels of the timeline: x = (t - start) *
/// pixelsPerSecond. Zoom is clamped to [kMinPixelsPerSecond, kMaxPixelsPerSecond] and the
/// start to [0, duration - visible span] (0 when everything fits).
struct TimelineScale {
  static constexpr double kMinPixelsPerSecond = 0.05;    ///< 4 h in 720 px
  static constexpr double kMaxPixelsPerSecond = 20000.0; ///< 0.05 ms a pixel

  double startSeconds = 0.0;
  double pixelsPerSecond = 100.0;

  double xOf(double seconds) const { return (seconds - startSeconds) * pixelsPerSecond; }
  double timeAt(double x) const { return startSeconds + x / pixelsPerSecond; }
  double visibleSeconds(double width) const { return width / pixelsPerSecond; }

  /// Shows [0, duration] in `width` pixels.
  static TimelineScale fitting(double durationSeconds, double width);
  /// Multiplies the zoom by `factor`, keeping the time under pixel `anchorX` in place.
  TimelineScale zoomed(double factor, double anchorX, double durationSeconds, double width) const;
  /// The same zoom with the start clamped so the view stays inside the take.
  TimelineScale clamped(double durationSeconds, double width) const;
};

/// The spacing in seconds of the timeline ruler's ticks: the smallest of 1, 2, 5 x 10^k
/// (plus 15 s, 30 s, 60 s ... for minutes) that puts at least `minPixels` between ticks.
double rulerStepSeconds(double pixelsPerSecond, double minPixels);

} // namespace twh::studio
