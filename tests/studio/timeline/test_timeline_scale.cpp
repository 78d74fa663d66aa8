#include "app/studio/timeline/TimeFormat.h"
#include "app/studio/timeline/TimelineScale.h"

#include <catch2/catch.hpp>

using namespace twh::studio;

TEST_CASE("time and pixels map both ways at several zooms", "[timeline]") {
  for (double pps : {0.5, 10.0, 100.0, 1234.5, 16000.0}) {
    TimelineScale scale;
    scale.pixelsPerSecond = pps;
    scale.startSeconds = 3.25;
    CHECK(scale.xOf(3.25) == Approx(0.0));
    CHECK(scale.xOf(4.25) == Approx(pps));
    for (double x : {0.0, 1.0, 333.0, 1200.0})
      CHECK(scale.xOf(scale.timeAt(x)) == Approx(x).margin(1e-9));
  }
}

TEST_CASE("fit-all shows the whole take, zoom keeps the anchor and clamps", "[timeline]") {
  const TimelineScale fit = TimelineScale::fitting(600.0, 1200.0);
  CHECK(fit.pixelsPerSecond == Approx(2.0));
  CHECK(fit.startSeconds == 0.0);
  CHECK(fit.timeAt(1200.0) == Approx(600.0));

  const TimelineScale zoomed = fit.zoomed(10.0, 600.0, 600.0, 1200.0);
  CHECK(zoomed.pixelsPerSecond == Approx(20.0));
  CHECK(zoomed.timeAt(600.0) == Approx(300.0)); // the time under the cursor stays
  CHECK(zoomed.visibleSeconds(1200.0) == Approx(60.0));

  const TimelineScale atEnd = zoomed.zoomed(1.0, 1199.0, 600.0, 1200.0);
  TimelineScale beyond = atEnd;
  beyond.startSeconds = 590.0;
  CHECK(beyond.clamped(600.0, 1200.0).startSeconds == Approx(540.0));
  beyond.startSeconds = -5.0;
  CHECK(beyond.clamped(600.0, 1200.0).startSeconds == 0.0);

  const TimelineScale tooFar = fit.zoomed(1e12, 0.0, 600.0, 1200.0);
  CHECK(tooFar.pixelsPerSecond == TimelineScale::kMaxPixelsPerSecond);
  const TimelineScale tooNear = fit.zoomed(1e-12, 0.0, 600.0, 1200.0);
  CHECK(tooNear.pixelsPerSecond == TimelineScale::kMinPixelsPerSecond);
}

TEST_CASE("ruler steps are round and at least the minimum spacing apart", "[timeline]") {
  CHECK(rulerStepSeconds(100.0, 90.0) == Approx(1.0));
  CHECK(rulerStepSeconds(1000.0, 90.0) == Approx(0.1));
  CHECK(rulerStepSeconds(20.0, 90.0) == Approx(5.0));
  CHECK(rulerStepSeconds(2.0, 90.0) == Approx(60.0));
  for (double pps : {0.05, 0.7, 3.0, 45.0, 999.0, 20000.0})
    CHECK(rulerStepSeconds(pps, 90.0) * pps >= 90.0 - 1e-6);
}

TEST_CASE("times print as mm:ss.mmm", "[timeline]") {
  CHECK(formatTime(0.0) == "00:00.000");
  CHECK(formatTime(12.3456) == "00:12.346");
  CHECK(formatTime(600.0) == "10:00.000");
  CHECK(formatTime(4515.5) == "75:15.500");
  CHECK(formatTime(-1.5) == "-00:01.500");
}
