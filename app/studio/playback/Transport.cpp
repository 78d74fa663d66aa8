#include "app/studio/playback/Transport.h"

#include <algorithm>
#include <cmath>

namespace twh::studio {

namespace {
constexpr int kTickMilliseconds = 15;
} // namespace

Transport::Transport(PlaybackClock* clock, QObject* parent) : QObject(parent), clock_(clock) {
  timer_.setInterval(kTickMilliseconds);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &Transport::tick);
}

void Transport::setClock(PlaybackClock* clock) {
  pause();
  clock_ = clock;
}

void Transport::setTake(std::int64_t frameCount, double fps, double durationSeconds) {
  pause();
  frameCount_ = std::max<std::int64_t>(frameCount, 0);
  fps_ = fps > 0.0 ? fps : 90.0;
  duration_ = std::max(durationSeconds, 0.0);
  rangeStart_ = rangeEnd_ = 0.0;
  setTime(0.0);
}

std::int64_t Transport::frame() const {
  if (frameCount_ == 0) return 0;
  const auto f = std::int64_t(std::floor(time_ * fps_ + 1e-6));
  return std::clamp<std::int64_t>(f, 0, frameCount_ - 1);
}

double Transport::loopStart() const {
  return rangeEnd_ > rangeStart_ ? rangeStart_ : 0.0;
}
double Transport::loopEnd() const {
  return rangeEnd_ > rangeStart_ ? rangeEnd_ : duration_;
}

void Transport::play() {
  if (playing_ || duration_ <= 0.0) return;
  if (loop_ && (time_ < loopStart() || time_ >= loopEnd()))
    time_ = direction_ > 0 ? loopStart() : loopEnd();
  else if (!loop_ && direction_ > 0 && time_ >= duration_)
    time_ = 0.0;
  else if (!loop_ && direction_ < 0 && time_ <= 0.0)
    time_ = duration_;
  playing_ = true;
  restartClock();
  timer_.start();
  emit playingChanged(true);
  emit timeChanged(time_);
}

void Transport::pause() {
  if (!playing_) return;
  tick();
  playing_ = false;
  timer_.stop();
  if (clock_) clock_->stop();
  emit playingChanged(false);
}

void Transport::togglePlay() {
  playing_ ? pause() : play();
}

void Transport::seek(double seconds) {
  setTime(seconds);
  if (playing_) restartClock();
}

void Transport::stepFrames(int frames) {
  pause();
  if (frameCount_ == 0) return;
  const std::int64_t target = std::clamp<std::int64_t>(frame() + frames, 0, frameCount_ - 1);
  setTime(double(target) / fps_);
}

void Transport::stepSeconds(double seconds) {
  seek(time_ + seconds);
}

void Transport::setSpeed(double speed) {
  const double clamped = std::clamp(speed, kMinSpeed, kMaxSpeed);
  if (clamped == speed_) return;
  if (playing_) tick();
  speed_ = clamped;
  if (playing_) restartClock();
  emit speedChanged(speed_, direction_);
}

void Transport::setLoopEnabled(bool enabled) {
  if (enabled == loop_) return;
  loop_ = enabled;
  emit loopChanged(loop_);
}

void Transport::setLoopRange(double startSeconds, double endSeconds) {
  const double first = std::clamp(std::min(startSeconds, endSeconds), 0.0, duration_);
  const double last = std::clamp(std::max(startSeconds, endSeconds), 0.0, duration_);
  if (last - first < 1.0 / fps_) {
    rangeStart_ = rangeEnd_ = 0.0;
  } else {
    rangeStart_ = first;
    rangeEnd_ = last;
  }
  emit loopChanged(loop_);
}

void Transport::shuttle(int direction) {
  if (playing_ && direction_ == direction) {
    setSpeed(speed_ * 2.0);
    return;
  }
  if (playing_) tick();
  direction_ = direction;
  speed_ = 1.0;
  emit speedChanged(speed_, direction_);
  if (playing_)
    restartClock();
  else
    play();
}

void Transport::shuttleForward() {
  shuttle(1);
}
void Transport::shuttleBackward() {
  shuttle(-1);
}

void Transport::shuttleStop() {
  pause();
  if (direction_ != 1 || speed_ != 1.0) {
    direction_ = 1;
    speed_ = 1.0;
    emit speedChanged(speed_, direction_);
  }
}

void Transport::tick() {
  if (!playing_ || !clock_) return;
  double t = anchor_ + clock_->elapsedSeconds() * speed_ * direction_;
  const double first = loop_ ? loopStart() : 0.0;
  const double last = loop_ ? loopEnd() : duration_;
  const double span = last - first;
  const bool past = direction_ > 0 ? t >= last : t <= first;
  if (!past) {
    setTime(t);
    return;
  }
  if (!loop_ || span <= 0.0) {
    setTime(direction_ > 0 ? last : first);
    playing_ = false;
    timer_.stop();
    clock_->stop();
    emit playingChanged(false);
    return;
  }
  const double wrapped = std::fmod(t - first, span); // >= 0 forward, <= 0 backward
  setTime(direction_ > 0 ? first + wrapped : last + wrapped);
  restartClock();
}

void Transport::restartClock() {
  anchor_ = time_;
  if (clock_) clock_->start(time_, speed_ * direction_);
}

void Transport::setTime(double seconds) {
  const double clamped = std::clamp(seconds, 0.0, duration_);
  time_ = clamped;
  emit timeChanged(time_);
}

} // namespace twh::studio
