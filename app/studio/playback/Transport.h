#pragma once

#include "app/studio/playback/PlaybackClock.h"

#include <QObject>
#include <QTimer>
#include <cstdint>

namespace twh::studio {

/// The playback state of the open take: the current time, play/pause, speed and direction
/// (J/K/L shuttle), frame and second steps and the loop. Time is the clock's elapsed real
/// time times the signed rate, counted from the time at the last start, seek or rate
/// change, so an audio clock drives it without drift. Times are clamped to [0, duration];
/// frames to [0, frameCount - 1]. The clock is not owned and must outlive playback.
class Transport : public QObject {
  Q_OBJECT

public:
  static constexpr double kMinSpeed = 0.25;
  static constexpr double kMaxSpeed = 2.0;

  explicit Transport(PlaybackClock* clock, QObject* parent = nullptr);

  /// Swaps the clock (pausing first); the new one must outlive playback.
  void setClock(PlaybackClock* clock);
  /// A new take: pauses, time 0, loop range cleared. frameCount 0 means no take.
  void setTake(std::int64_t frameCount, double fps, double durationSeconds);

  double time() const { return time_; }
  double duration() const { return duration_; }
  double fps() const { return fps_; }
  std::int64_t frameCount() const { return frameCount_; }
  /// The motion frame shown at time(): floor(time * fps), clamped to the take.
  std::int64_t frame() const;
  bool isPlaying() const { return playing_; }
  /// Speed magnitude in [kMinSpeed, kMaxSpeed] and direction (+1 forward, -1 backward).
  double speed() const { return speed_; }
  int direction() const { return direction_; }
  bool loopEnabled() const { return loop_; }
  /// The span playback loops over: the loop range when one is set, else the whole take.
  double loopStart() const;
  double loopEnd() const;

public slots:
  void play();
  void pause();
  void togglePlay();
  /// Moves to `seconds` (clamped), keeping play state.
  void seek(double seconds);
  /// Pauses and moves by whole motion frames from the current frame.
  void stepFrames(int frames);
  /// Moves by `seconds` keeping play state.
  void stepSeconds(double seconds);
  /// Speed magnitude, clamped to [kMinSpeed, kMaxSpeed].
  void setSpeed(double speed);
  void setLoopEnabled(bool enabled);
  /// The range to loop; a range shorter than one frame clears it.
  void setLoopRange(double startSeconds, double endSeconds);
  /// L: play forward at 1x, or double the forward speed when already playing forward.
  void shuttleForward();
  /// J: the same backwards.
  void shuttleBackward();
  /// K: pause and reset the shuttle to forward 1x.
  void shuttleStop();
  /// Reads the clock and advances time (the timer calls it while playing; tests call it).
  void tick();

signals:
  void timeChanged(double seconds);
  void playingChanged(bool playing);
  void speedChanged(double speed, int direction);
  void loopChanged(bool enabled);

private:
  void restartClock();
  void setTime(double seconds);
  void shuttle(int direction);

  PlaybackClock* clock_;
  QTimer timer_;
  std::int64_t frameCount_ = 0;
  double fps_ = 90.0;
  double duration_ = 0.0;
  double time_ = 0.0;
  double anchor_ = 0.0; ///< time when the clock last started
  double speed_ = 1.0;
  int direction_ = 1;
  bool playing_ = false;
  bool loop_ = false;
  double rangeStart_ = 0.0;
  double rangeEnd_ = 0.0; ///< rangeEnd_ <= rangeStart_: no range
};

} // namespace twh::studio
