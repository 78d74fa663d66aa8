#include "app/studio/playback/HeardTimeFilter.h"

#include <algorithm>
#include <cmath>

namespace twh::studio {

void HeardTimeFilter::addReading(double wallSeconds, double heardSeconds) {
  if (!started_) {
    if (heardSeconds <= 0.0) return;
    started_ = true;
    restartAt({wallSeconds, heardSeconds - wallSeconds});
    return;
  }
  const Offset reading{wallSeconds, heardSeconds - wallSeconds};
  if (std::abs(reading.heardMinusWall - offset_) > kResyncSeconds) {
    restartAt(reading);
    return;
  }
  window_.push_back(reading);
  windowSum_ += reading.heardMinusWall;
  while (window_.front().wallSeconds < wallSeconds - kWindowSeconds) {
    windowSum_ -= window_.front().heardMinusWall;
    window_.pop_front();
  }
  const double mean = windowSum_ / double(window_.size());
  const double maxStep = kSlewRate * std::max(wallSeconds - lastWall_, 0.0);
  offset_ += std::clamp(mean - offset_, -maxStep, maxStep);
  lastWall_ = wallSeconds;
}

double HeardTimeFilter::heardAt(double wallSeconds) const {
  if (!started_) return 0.0;
  return std::max(std::max(wallSeconds, lastWall_) + offset_, 0.0);
}

void HeardTimeFilter::restartAt(const Offset& reading) {
  window_.assign(1, reading);
  windowSum_ = reading.heardMinusWall;
  offset_ = reading.heardMinusWall;
  lastWall_ = reading.wallSeconds;
}

} // namespace twh::studio
