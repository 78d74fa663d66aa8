// The audio clock against a real output device: a private PulseAudio server whose null sink
// consumes samples at 48 kHz on the system's monotonic clock, as a sound card does on its
// crystal. Generated 44.1 kHz speech plays through AudioClock at several transport rates; the
// seconds it reports heard are sampled against a steady wall clock. Sync holds when their
// offset (the device latency) stays within one motion frame over ten minutes:
// `test_audio_sync "[soak]"` measures that (not run by CI); the CI case plays ~25 s.
#include "StudioTestApp.h"
#include "app/studio/AudioClock.h"
#include "core/takes/DemoTakeGenerator.h"

#include <QAudioDevice>
#include <QMediaDevices>
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using namespace twh::studio;

namespace {

constexpr double kFrameSeconds = 1.0 / 90.0;
constexpr double kTenMinutes = 600.0;
/// The first second after the sound starts, while the clock's filter gathers readings, is
/// left out of the fit (its offset may be off by up to about a frame and a half).
constexpr double kSettleSeconds = 1.0;
constexpr int kSinkRate = 48000;
constexpr int kAudioRate = 44100;
constexpr char kSinkDescription[] = "TWH-sync-test-sink";

/// A PulseAudio server of this test alone: its runtime, config and socket in a temporary
/// folder (so nothing of the user's is touched and parallel runs cannot meet), one null sink
/// at kSinkRate, anonymous access. As root PulseAudio warns that it is not meant for root and
/// runs all the same; only XDG_RUNTIME_DIR and HOME need to point somewhere writable. The
/// server is this process's child and dies with it; the destructor stops it.
class PrivatePulseAudio {
public:
  PrivatePulseAudio() : dir_("audio-sync-pulse") {
    const std::string root = dir_.path.string();
    socket_ = root + "/native";
    log_ = root + "/pulseaudio.log";
    const std::string sink =
        "--load=module-null-sink sink_name=twh_sync_test rate=" + std::to_string(kSinkRate) +
        " sink_properties=device.description=" + kSinkDescription;
    const std::string protocol =
        "--load=module-native-protocol-unix auth-anonymous=1 socket=" + socket_;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      ::setenv("HOME", root.c_str(), 1);
      ::setenv("XDG_RUNTIME_DIR", root.c_str(), 1);
      ::setenv("XDG_CONFIG_HOME", root.c_str(), 1);
      const int log = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
      ::dup2(log, STDOUT_FILENO);
      ::dup2(log, STDERR_FILENO);
      ::execlp("pulseaudio", "pulseaudio", "--daemonize=no", "-n", "--exit-idle-time=-1",
               "--use-pid-file=no", "--realtime=no", "--high-priority=no", sink.c_str(),
               protocol.c_str(), static_cast<char*>(nullptr));
      std::perror("cannot run pulseaudio");
      ::_exit(127);
    }
    // The socket appears once the protocol module is loaded, after the sink.
    for (int waited = 0; pid_ > 0 && waited < 10000; waited += 20) {
      if (std::filesystem::exists(socket_)) return;
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    stop();
  }
  ~PrivatePulseAudio() { stop(); }

  bool running() const { return pid_ > 0; }
  /// For clients: PULSE_SERVER's value.
  std::string server() const { return "unix:" + socket_; }
  /// What the server printed (why it did not start).
  std::string log() const {
    std::ifstream in(log_);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }

private:
  void stop() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  test::TempDir dir_;
  std::string socket_;
  std::string log_;
  pid_t pid_ = -1;
};

/// The process's private server, started before Qt Multimedia first looks for devices (it
/// connects once, to the server PULSE_SERVER names). Null when pulseaudio cannot start.
PrivatePulseAudio* privateServer() {
  static PrivatePulseAudio* server = [] {
    auto* started = new PrivatePulseAudio;
    if (!started->running()) {
      WARN("pulseaudio did not start; no device to test against. Its log:\n" << started->log());
      delete started;
      return static_cast<PrivatePulseAudio*>(nullptr);
    }
    ::setenv("PULSE_SERVER", started->server().c_str(), 1);
    return started;
  }();
  return server;
}

/// The output device Qt lists for the private server's null sink (null when not listed).
QAudioDevice testSink() {
  for (const QAudioDevice& device : QMediaDevices::audioOutputs())
    if (device.description() == QLatin1String(kSinkDescription)) return device;
  return {};
}

/// How the clock's seconds heard compared with the wall clock over one run: the offset
/// (heard minus wall) fitted as intercept + slope * wall, and its extremes.
struct SyncFit {
  std::size_t samples = 0;
  double intercept = 0.0;
  double slope = 0.0;
  double lowest = 0.0;
  double highest = 0.0;
  double firstHeardWall = -1.0; ///< when the clock first moved; -1: never
  int underruns = 0;
  bool fellBackToWallClock = false;
  double spread() const { return highest - lowest; }
  double driftOver(double seconds) const { return std::abs(slope) * seconds; }
};

SyncFit fitOffsets(const std::vector<double>& wall, const std::vector<double>& offset) {
  SyncFit fit;
  fit.samples = wall.size();
  if (wall.size() < 2) return fit;
  const double n = double(wall.size());
  double meanWall = 0.0, meanOffset = 0.0;
  for (std::size_t i = 0; i < wall.size(); ++i)
    meanWall += wall[i] / n, meanOffset += offset[i] / n;
  double covariance = 0.0, variance = 0.0;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    covariance += (wall[i] - meanWall) * (offset[i] - meanOffset);
    variance += (wall[i] - meanWall) * (wall[i] - meanWall);
  }
  fit.slope = variance > 0.0 ? covariance / variance : 0.0;
  fit.intercept = meanOffset - fit.slope * meanWall;
  const auto [low, high] = std::minmax_element(offset.begin(), offset.end());
  fit.lowest = *low;
  fit.highest = *high;
  return fit;
}

/// Plays from `mediaSeconds` at `rate` for `seconds` of wall time, sampling the clock every
/// few milliseconds once sound is heard (before, it reads 0 while the first buffer fills).
SyncFit playAndMeasure(AudioClock& clock, double mediaSeconds, double rate, double seconds) {
  using Steady = std::chrono::steady_clock;
  std::vector<double> wall, offset;
  double firstHeardWall = -1.0;
  clock.start(mediaSeconds, rate);
  const Steady::time_point start = Steady::now();
  for (;;) {
    QApplication::processEvents(QEventLoop::AllEvents, 2);
    const double before = std::chrono::duration<double>(Steady::now() - start).count();
    const double heard = clock.elapsedSeconds();
    const double after = std::chrono::duration<double>(Steady::now() - start).count();
    if (after >= seconds) break;
    if (heard > 0.0 && firstHeardWall < 0.0) firstHeardWall = before;
    // Before the sound starts the clock reads 0; then the filter settles.
    if (heard > 0.0 && before > firstHeardWall + kSettleSeconds) {
      wall.push_back(0.5 * (before + after));
      offset.push_back(heard - wall.back());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  SyncFit fit = fitOffsets(wall, offset);
  fit.firstHeardWall = firstHeardWall;
  fit.fellBackToWallClock = clock.failed();
  fit.underruns = clock.underruns();
  clock.stop();
  std::printf("audio sync at %+.2fx over %.0f s: heard from %.3f s, %zu samples, offset "
              "%.2f to %.2f ms (spread %.2f ms), drift %.3f ms/min, %.3f ms over 10 min, "
              "%d underruns\n",
              rate, seconds, fit.firstHeardWall, fit.samples, fit.lowest * 1e3, fit.highest * 1e3,
              fit.spread() * 1e3, fit.slope * 60e3, fit.driftOver(kTenMinutes) * 1e3,
              fit.underruns);
  return fit;
}

/// What a short run may spread: the device's count moves in ~10 ms steps, so one run's
/// offset already spreads by most of a frame; two frames still catch a stalled start, a
/// wrong rate or a shrinking buffer (each of which spread it by tens of frames). The issue's
/// one frame over ten minutes is checked by the soak case.
constexpr double kShortRunSpreadSeconds = 2.0 * kFrameSeconds;

void checkInSync(const SyncFit& fit, double spreadLimit) {
  REQUIRE_FALSE(fit.fellBackToWallClock);
  REQUIRE(fit.samples > 100);
  // The sound starts within the device's buffer time (the sink never idles, see below).
  CHECK(fit.firstHeardWall < 0.5);
  // Never ahead of the wall clock: nothing is heard before it is played.
  CHECK(fit.highest <= 0.001);
  // When the device ran dry the sound paused and the clock rightly with it, so the offset to
  // the wall clock moved: that run says nothing about drift.
  if (fit.underruns > 0) {
    WARN(fit.underruns << " underrun(s): the machine was too busy to feed the device");
    return;
  }
  CHECK(fit.spread() < spreadLimit);
}

/// Drift over ten minutes, from a run long enough to tell it from the device's ~10 ms steps.
void checkDriftOverTenMinutes(const SyncFit& fit) {
  CHECK(fit.driftOver(kTenMinutes) < kFrameSeconds);
}

/// A second clock playing silence on the same sink for as long as it lives. An idle null sink
/// renders up to 2 s of silence ahead and does not rewind it for a new stream, which then
/// waits that out (a sound card starts at once); with one stream always playing it does not.
struct SinkKeptBusy {
  AudioClock silence;
  explicit SinkKeptBusy(const QAudioDevice& sink) : silence(sink) {
    silence.start(0.0, 1.0);
    test::processUntil([&] { return silence.elapsedSeconds() > 0.0; }, 5000);
  }
};

/// Speech at kAudioRate, so the clock resamples to the sink's rate.
std::shared_ptr<const twh::Audio> speech(double seconds) {
  twh::DemoTakeOptions options;
  options.seconds = seconds;
  options.sampleRate = kAudioRate;
  return std::make_shared<const twh::Audio>(twh::generateDemoVoice(options));
}

} // namespace

TEST_CASE("the audio clock keeps time with a real device at every rate", "[audio]") {
  PrivatePulseAudio* server = privateServer();
  if (!server) {
    SUCCEED("skipped: no PulseAudio server");
    return;
  }
  test::studioApp();
  const QAudioDevice sink = testSink();
  REQUIRE_FALSE(sink.isNull());
  REQUIRE(sink.preferredFormat().sampleRate() == kSinkRate);

  const SinkKeptBusy busy(sink);
  AudioClock clock(sink);
  clock.setAudio(speech(40.0));
  REQUIRE(clock.deviceName() == QLatin1String(kSinkDescription));
  // Forward at 1x and 2x, backwards at half speed: about 25 s in all. A few seconds resolve
  // drift only to about 1 ms/s (the device's count moves in steps of ~10 ms), so here the
  // offset must stay within two frames in each run; the soak case measures ten minutes.
  for (const auto& [mediaSeconds, rate, seconds] :
       {std::tuple{0.0, 1.0, 10.0}, std::tuple{5.0, 2.0, 8.0}, std::tuple{30.0, -0.5, 6.0}}) {
    INFO("rate " << rate);
    checkInSync(playAndMeasure(clock, mediaSeconds, rate, seconds), kShortRunSpreadSeconds);
  }
}

TEST_CASE("the audio clock keeps time with a real device for ten minutes", "[.soak][audio]") {
  PrivatePulseAudio* server = privateServer();
  REQUIRE(server);
  test::studioApp();
  const QAudioDevice sink = testSink();
  REQUIRE_FALSE(sink.isNull());
  const SinkKeptBusy busy(sink);
  AudioClock clock(sink);
  clock.setAudio(speech(kTenMinutes + 5.0));
  const SyncFit fit = playAndMeasure(clock, 0.0, 1.0, kTenMinutes);
  checkInSync(fit, kFrameSeconds);
  checkDriftOverTenMinutes(fit);
}
