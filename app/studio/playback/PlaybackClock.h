#pragma once

#include <QElapsedTimer>

namespace twh::studio {

/// What drives playback time: it counts the real seconds played since start(). An audio
/// clock also plays the take's audio from `mediaSeconds` at `rate` (negative: backwards),
/// so that the time shown is the time heard.
class PlaybackClock {
public:
  virtual ~PlaybackClock() = default;
  virtual void start(double mediaSeconds, double rate) = 0;
  virtual void stop() = 0;
  /// Real seconds since start(); 0 when stopped.
  virtual double elapsedSeconds() const = 0;
};

/// A clock without sound: the monotonic wall clock.
class WallClock final : public PlaybackClock {
public:
  void start(double, double) override { timer_.start(); }
  void stop() override { timer_.invalidate(); }
  double elapsedSeconds() const override {
    return timer_.isValid() ? double(timer_.nsecsElapsed()) * 1e-9 : 0.0;
  }

private:
  QElapsedTimer timer_;
};

} // namespace twh::studio
