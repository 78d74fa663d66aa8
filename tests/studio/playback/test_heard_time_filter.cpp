#include "app/studio/playback/HeardTimeFilter.h"

#include <catch2/catch.hpp>
#include <cmath>

using twh::studio::HeardTimeFilter;

namespace {

/// A device 50 ms behind the wall clock whose count only moves in whole 10 ms blocks, read
/// every 3 ms, optionally running `ppm` parts per million slow.
double coarseDevice(double wall, double ppm = 0.0) {
  const double heard = (wall - 0.05) * (1.0 - ppm * 1e-6);
  return std::max(std::floor(heard / 0.01) * 0.01, 0.0);
}

} // namespace

TEST_CASE("the heard-time filter stands at zero until the device has played something") {
  HeardTimeFilter filter;
  CHECK(filter.heardAt(1.0) == 0.0);
  filter.addReading(0.02, 0.0);
  CHECK(filter.heardAt(0.03) == 0.0);
  filter.addReading(0.07, 0.01);
  CHECK(filter.heardAt(0.07) == Approx(0.01));
}

TEST_CASE("the heard-time filter smooths the device's 10 ms steps and never runs backwards") {
  HeardTimeFilter filter;
  double previous = 0.0, worst = 0.0;
  for (double wall = 0.0; wall < 30.0; wall += 0.003) {
    filter.addReading(wall, coarseDevice(wall));
    const double heard = filter.heardAt(wall);
    CHECK(heard >= previous);
    previous = heard;
    // Once the window has filled, the clock is within a few ms of the device's true time
    // (the middle of its 10 ms blocks), where the raw count jumps by 10 ms.
    if (wall > 10.0) worst = std::max(worst, std::abs(heard - (wall - 0.05 - 0.005)));
  }
  INFO("worst error after 10 s: " << worst * 1e3 << " ms");
  CHECK(worst < 0.003);
}

TEST_CASE("the heard-time filter follows a device that runs slow instead of the wall clock") {
  HeardTimeFilter filter;
  double lastError = 0.0;
  for (double wall = 0.0; wall < 120.0; wall += 0.003) {
    filter.addReading(wall, coarseDevice(wall, 500.0)); // 30 ms a minute behind
    lastError = filter.heardAt(wall) - ((wall - 0.05) * (1.0 - 500e-6) - 0.005);
  }
  INFO("error after 2 minutes: " << lastError * 1e3 << " ms");
  // The 8-s mean lags a drifting offset by about half its window: 500 ppm x 4 s = 2 ms.
  CHECK(std::abs(lastError) < 0.004);
}

TEST_CASE("the heard-time filter starts over when the device jumps (a stall or an underrun)") {
  HeardTimeFilter filter;
  for (double wall = 0.0; wall < 5.0; wall += 0.003)
    filter.addReading(wall, coarseDevice(wall));
  // The device stops for half a second: the clock runs on at most kResyncSeconds past it,
  // then starts over from the device's reading.
  const double stalledAt = coarseDevice(5.0);
  double ahead = 0.0;
  for (double wall = 5.0; wall < 5.5; wall += 0.003) {
    filter.addReading(wall, stalledAt);
    ahead = std::max(ahead, filter.heardAt(wall) - stalledAt);
  }
  CHECK(ahead > 0.1);
  CHECK(ahead < HeardTimeFilter::kResyncSeconds + 0.01);
  // It carries on from where it stopped, and the clock settles on it again.
  double error = 1.0;
  for (double wall = 5.5; wall < 20.0; wall += 0.003) {
    const double device = stalledAt + std::floor((wall - 5.5) / 0.01) * 0.01;
    filter.addReading(wall, device);
    error = filter.heardAt(wall) - (stalledAt + (wall - 5.5) - 0.005);
  }
  INFO("error 14.5 s after the stall: " << error * 1e3 << " ms");
  CHECK(std::abs(error) < 0.003);
}
