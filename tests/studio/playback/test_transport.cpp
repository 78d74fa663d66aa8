#include "app/studio/playback/AudioClock.h"
#include "app/studio/playback/Transport.h"
#include "tests/studio/StudioTestApp.h"

#include <catch2/catch.hpp>

using namespace twh::studio;

namespace {

/// A clock the test moves by hand, recording how playback restarted it.
class FakeClock final : public PlaybackClock {
public:
  void start(double mediaSeconds, double rate) override {
    running = true;
    elapsed = 0.0;
    lastStartMedia = mediaSeconds;
    lastRate = rate;
    ++starts;
  }
  void stop() override { running = false; }
  double elapsedSeconds() const override { return running ? elapsed : 0.0; }

  bool running = false;
  double elapsed = 0.0;
  double lastStartMedia = -1.0;
  double lastRate = 0.0;
  int starts = 0;
};

struct Fixture {
  FakeClock clock;
  Transport transport{&clock};
  Fixture() {
    test::studioApp();
    transport.setTake(900, 90.0, 10.0); // 10 s at 90 fps
  }
  void advance(double seconds) {
    clock.elapsed += seconds;
    transport.tick();
  }
};

} // namespace

TEST_CASE("playing advances time by the clock times the speed", "[transport]") {
  Fixture f;
  f.transport.play();
  REQUIRE(f.transport.isPlaying());
  CHECK(f.clock.lastStartMedia == 0.0);
  f.advance(1.5);
  CHECK(f.transport.time() == Approx(1.5));
  CHECK(f.transport.frame() == 135);
  f.transport.setSpeed(0.5);
  CHECK(f.clock.lastStartMedia == Approx(1.5)); // re-anchored
  CHECK(f.clock.lastRate == Approx(0.5));
  f.advance(2.0);
  CHECK(f.transport.time() == Approx(2.5));
  f.transport.setSpeed(9.0);
  CHECK(f.transport.speed() == Transport::kMaxSpeed);
  f.transport.setSpeed(0.01);
  CHECK(f.transport.speed() == Transport::kMinSpeed);
}

TEST_CASE("frame steps pause, land on frame times and clamp to the take", "[transport]") {
  Fixture f;
  f.transport.seek(1.0);
  f.transport.play();
  f.transport.stepFrames(1);
  CHECK_FALSE(f.transport.isPlaying());
  CHECK(f.transport.frame() == 91);
  CHECK(f.transport.time() == Approx(91.0 / 90.0));
  f.transport.stepFrames(-5);
  CHECK(f.transport.frame() == 86);
  f.transport.stepFrames(-1000);
  CHECK(f.transport.frame() == 0);
  f.transport.stepFrames(100000);
  CHECK(f.transport.frame() == 899);
  f.transport.seek(5.0);
  f.transport.stepSeconds(1.0);
  CHECK(f.transport.time() == Approx(6.0));
  f.transport.stepSeconds(-100.0);
  CHECK(f.transport.time() == 0.0);
  f.transport.seek(1e9);
  CHECK(f.transport.time() == 10.0);
  CHECK(f.transport.frame() == 899);
}

TEST_CASE("playback stops at the end without loop and wraps with loop", "[transport]") {
  Fixture f;
  f.transport.seek(9.5);
  f.transport.play();
  f.advance(1.0);
  CHECK_FALSE(f.transport.isPlaying());
  CHECK(f.transport.time() == 10.0);
  f.transport.play(); // from the end: starts over
  CHECK(f.transport.time() == 0.0);
  f.transport.pause();

  f.transport.setLoopRange(4.0, 2.0); // either order
  f.transport.setLoopEnabled(true);
  CHECK(f.transport.loopStart() == 2.0);
  CHECK(f.transport.loopEnd() == 4.0);
  f.transport.play(); // outside the range: jumps into it
  CHECK(f.transport.time() == 2.0);
  f.advance(1.5);
  CHECK(f.transport.time() == Approx(3.5));
  f.advance(1.0); // 4.5 -> wraps to 2.5
  CHECK(f.transport.isPlaying());
  CHECK(f.transport.time() == Approx(2.5));
  CHECK(f.clock.lastStartMedia == Approx(2.5));

  f.transport.setLoopRange(3.0, 3.001); // shorter than a frame: whole take
  CHECK(f.transport.loopStart() == 0.0);
  CHECK(f.transport.loopEnd() == 10.0);
}

TEST_CASE("J/K/L shuttle plays backward and forward at doubling speeds", "[transport]") {
  Fixture f;
  f.transport.seek(5.0);
  f.transport.shuttleForward();
  CHECK(f.transport.isPlaying());
  CHECK(f.transport.speed() == 1.0);
  f.transport.shuttleForward();
  CHECK(f.transport.speed() == 2.0);
  f.advance(1.0);
  CHECK(f.transport.time() == Approx(7.0));
  f.transport.shuttleBackward();
  CHECK(f.transport.direction() == -1);
  CHECK(f.transport.speed() == 1.0);
  CHECK(f.clock.lastRate == -1.0);
  f.advance(3.0);
  CHECK(f.transport.time() == Approx(4.0));
  f.advance(10.0); // runs into the start and stops there
  CHECK_FALSE(f.transport.isPlaying());
  CHECK(f.transport.time() == 0.0);
  f.transport.shuttleStop();
  CHECK(f.transport.direction() == 1);
  CHECK(f.transport.speed() == 1.0);
}

TEST_CASE("without an audio output the clock is the silent wall clock", "[transport]") {
  test::studioApp();
  const auto clock = makePlaybackClock({}, QAudioDevice());
  REQUIRE(clock);
  CHECK(dynamic_cast<WallClock*>(clock.get()) != nullptr);
  Transport transport(clock.get());
  transport.setTake(900, 90.0, 10.0);
  transport.play();
  QThread::msleep(120);
  transport.tick();
  CHECK(transport.time() > 0.1);
  CHECK(transport.time() < 1.0);
}
