#pragma once

#include <deque>

namespace twh::studio {

/// Turns an audio device's coarse count of the seconds heard into a steady clock. Through Qt
/// Multimedia and PulseAudio that count is the server's read position minus its sink's
/// latency, both learnt from timing reports that arrive now and then and carried forward
/// with the wall clock in between: it steps at each report, and the latency Qt averages
/// changes as the server's blocks come and go, so read as it is it would shake the motion.
/// The filter
/// keeps the wall clock's pace and moves its offset to the device's mean offset over the last
/// kWindowSeconds, at most kSlewRate seconds per second, so time never runs backwards and
/// never drifts from the device. A reading kResyncSeconds away from the estimate (the device
/// stalled, e.g. an underrun) starts it over from that reading: the one case where time
/// steps back (by at most kResyncSeconds). Before the device has played
/// anything the clock stands at 0.
class HeardTimeFilter {
public:
  static constexpr double kWindowSeconds = 8.0;
  static constexpr double kSlewRate = 0.02;
  static constexpr double kResyncSeconds = 0.15;

  /// A reading of the device: `heardSeconds` counted at `wallSeconds` since playback began.
  /// Wall times must not decrease.
  void addReading(double wallSeconds, double heardSeconds);
  /// The seconds heard at `wallSeconds` (not before the last reading's time).
  double heardAt(double wallSeconds) const;

private:
  struct Offset {
    double wallSeconds;
    double heardMinusWall;
  };
  void restartAt(const Offset& reading);

  std::deque<Offset> window_;
  double windowSum_ = 0.0;
  double offset_ = 0.0; ///< heard minus wall, as the clock reports it
  double lastWall_ = 0.0;
  bool started_ = false;
};

} // namespace twh::studio
