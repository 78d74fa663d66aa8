// The audio clock against a real output device: a private PulseAudio server whose null sink
// consumes samples at 48 kHz on the system's monotonic clock, as a sound card does on its
// crystal. Generated 44.1 kHz speech plays through AudioClock at several transport rates; the
// seconds it reports heard are sampled against a steady wall clock. Sync holds when their
// offset (the device latency) stays within one motion frame over ten minutes:
// `test_audio_sync "[soak]"` measures that (not run by CI); the CI case plays ~25 s.
#include "app/studio/playback/AudioClock.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/studio/StudioTestApp.h"
#include "tests/support/Skip.h"

#include <QAudioDevice>
#include <QAudioSource>
#include <QMediaDevices>
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <fcntl.h>
#include <fstream>
#include <optional>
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
constexpr char kMonitorDescription[] = "TWH-sync-test-monitor";

/// A PulseAudio server of this test alone: its runtime, config and socket in a temporary
/// folder (so nothing of the user's is touched and parallel runs cannot meet), one null sink
/// at kSinkRate, anonymous access. As root PulseAudio warns that it is not meant for root and
/// runs all the same; only XDG_RUNTIME_DIR and HOME need to point somewhere writable. The
/// server is this process's child and dies with it; the destructor stops it.
class PrivatePulseAudio {
public:
  PrivatePulseAudio() : dir_("audio-sync-pulse") {
    const std::string root = dir_.path().string();
    socket_ = root + "/native";
    log_ = root + "/pulseaudio.log";
    const std::string sink =
        "--load=module-null-sink sink_name=twh_sync_test rate=" + std::to_string(kSinkRate) +
        " sink_properties=device.description=" + kSinkDescription;
    // Qt lists no monitor sources, so the sink's monitor is offered as a source of its own.
    const std::string monitor = std::string("--load=module-remap-source source_name=twh_sync_"
                                            "monitor master=twh_sync_test.monitor "
                                            "source_properties=device.description=") +
                                kMonitorDescription;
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
               monitor.c_str(), protocol.c_str(), static_cast<char*>(nullptr));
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

/// The input Qt lists for the null sink's monitor: what the sink consumed, sample for sample.
QAudioDevice testSinkMonitor() {
  for (const QAudioDevice& device : QMediaDevices::audioInputs())
    if (device.description() == QLatin1String(kMonitorDescription)) return device;
  return {};
}

using Steady = std::chrono::steady_clock;

/// Records the test sink's monitor and counts, from the first sound, the seconds of it the
/// sink has consumed: the ground truth for what a listener has heard, independent of Qt's
/// and the clock's own arithmetic. The clock follows its device; this checks that it does.
class SinkMonitor {
public:
  static constexpr float kOnsetLevel = 0.01f;
  static constexpr double kQuietSeconds = 0.3;

  explicit SinkMonitor(const QAudioDevice& monitor)
      : format_(monitor.preferredFormat()), source_(monitor, format_) {
    source_.setBufferSize(format_.bytesForDuration(20000));
    input_ = source_.start();
    if (input_) QObject::connect(input_, &QIODevice::readyRead, input_, [this] { read(); });
  }
  bool recording() const { return input_ && source_.error() == QAudio::NoError; }
  /// Waits until the sink has been quiet for kQuietSeconds (the last run's tail is through),
  /// then takes the next sample louder than kOnsetLevel as the onset.
  void awaitOnset() {
    quietFrames_ = 0;
    test::processUntil([&] { return quietFrames_ > kQuietSeconds * format_.sampleRate(); }, 5000);
    onsetFrame_ = -1;
  }
  /// Seconds the sink had consumed since the onset by `now`; negative before the onset.
  /// Recorded blocks arrive late by a varying delay, never early: each recent block, carried
  /// forward at the sink's pace to `now`, is a lower bound, and the highest is the closest.
  double secondsSinceOnset(Steady::time_point now) const {
    double best = -1.0;
    for (const Block& block : recent_) {
      if (onsetFrame_ < 0 || block.framesAfter <= onsetFrame_) continue;
      const double since = std::chrono::duration<double>(now - block.arrived).count();
      best = std::max(best, double(block.framesAfter - onsetFrame_) / format_.sampleRate() + since);
    }
    return best;
  }

private:
  void read() {
    if (!input_) return;
    const QByteArray bytes = input_->readAll();
    const qint64 frameBytes = format_.bytesPerFrame();
    const qint64 count = bytes.size() / frameBytes;
    for (qint64 f = 0; f < count; ++f) {
      const bool loud =
          std::abs(format_.normalizedSampleValue(bytes.constData() + f * frameBytes)) > kOnsetLevel;
      quietFrames_ = loud ? 0 : quietFrames_ + 1;
      if (loud && onsetFrame_ < 0) onsetFrame_ = frames_ + f;
    }
    frames_ += count;
    const Steady::time_point now = Steady::now();
    recent_.push_back({now, frames_});
    while (now - recent_.front().arrived > kRecentBlocks)
      recent_.pop_front();
  }

  QAudioFormat format_;
  QAudioSource source_;
  QIODevice* input_ = nullptr;
  qint64 frames_ = 0;
  qint64 onsetFrame_ = 0;
  qint64 quietFrames_ = 0;
  struct Block {
    Steady::time_point arrived;
    qint64 framesAfter; ///< frames recorded up to the block's end
  };
  static constexpr std::chrono::milliseconds kRecentBlocks{500};
  std::deque<Block> recent_;
};

/// The media second of the first sample of `audio` from `fromSeconds` on louder than the
/// monitor's onset level.
double onsetSeconds(const twh::Audio& audio, double fromSeconds) {
  const auto first = audio.samples.begin() + std::ptrdiff_t(fromSeconds * audio.sampleRate);
  const auto loud = std::find_if(first, audio.samples.end(), [](float sample) {
    return std::abs(sample) > SinkMonitor::kOnsetLevel;
  });
  return double(loud - audio.samples.begin()) / audio.sampleRate;
}

/// An offset sampled over one run (heard minus a reference), fitted as intercept + slope *
/// wall, and its extremes.
struct OffsetFit {
  std::size_t samples = 0;
  double intercept = 0.0;
  double slope = 0.0;
  double lowest = 0.0;
  double highest = 0.0;
  /// The extremes of the offset about the fitted line: its jitter, drift aside.
  double belowLine = 0.0;
  double aboveLine = 0.0;
  double firstWall = 0.0;
  double lastWall = 0.0;
  double spread() const { return highest - lowest; }
  double jitter() const { return aboveLine - belowLine; }
  /// The fitted offset halfway through the run.
  double mean() const { return intercept + slope * 0.5 * (firstWall + lastWall); }
  double driftOver(double seconds) const { return std::abs(slope) * seconds; }
};

OffsetFit fitOffsets(const std::vector<double>& wall, const std::vector<double>& offset) {
  OffsetFit fit;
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
  fit.firstWall = wall.front();
  fit.lastWall = wall.back();
  for (std::size_t i = 0; i < wall.size(); ++i) {
    const double residual = offset[i] - (fit.intercept + fit.slope * wall[i]);
    fit.belowLine = std::min(fit.belowLine, residual);
    fit.aboveLine = std::max(fit.aboveLine, residual);
  }
  return fit;
}

/// One run of the clock: its seconds heard against the wall clock (the device's pace) and,
/// when the sink's monitor is recorded, against the seconds the sink really consumed (sync).
struct SyncRun {
  OffsetFit againstWall;
  std::optional<OffsetFit> againstSink;
  double firstHeardWall = -1.0; ///< when the clock first moved; -1: never
  int underruns = 0;
  bool fellBackToWallClock = false;
};

void print(const char* what, const OffsetFit& fit) {
  std::printf("  heard - %s: %zu samples, offset %.2f to %.2f ms (spread %.2f ms), jitter "
              "about the fit %.2f ms, drift %.3f ms/min = %.3f ms over 10 min\n",
              what, fit.samples, fit.lowest * 1e3, fit.highest * 1e3, fit.spread() * 1e3,
              fit.jitter() * 1e3, fit.slope * 60e3, fit.driftOver(kTenMinutes) * 1e3);
}

/// Plays `audio` from `mediaSeconds` at `rate` for `seconds` of wall time, sampling the
/// clock every few milliseconds once sound is heard (before, it reads 0 while the first
/// buffer fills). With a monitor (forward play only) the sink's consumed seconds are sampled
/// too, counted from the first loud sample played.
SyncRun playAndMeasure(AudioClock& clock, const twh::Audio& audio, double mediaSeconds, double rate,
                       double seconds, SinkMonitor* monitor = nullptr) {
  std::vector<double> wall, offset, sinkWall, sinkOffset;
  // Device seconds from the start to the first loud sample.
  const double onsetDeviceSeconds =
      monitor ? (onsetSeconds(audio, mediaSeconds) - mediaSeconds) / rate : 0.0;
  if (monitor) monitor->awaitOnset();
  SyncRun run;
  clock.start(mediaSeconds, rate);
  const Steady::time_point start = Steady::now();
  for (;;) {
    QApplication::processEvents(QEventLoop::AllEvents, 2);
    const Steady::time_point now = Steady::now();
    const double before = std::chrono::duration<double>(now - start).count();
    const double heard = clock.elapsedSeconds();
    const double after = std::chrono::duration<double>(Steady::now() - start).count();
    if (after >= seconds) break;
    if (heard > 0.0 && run.firstHeardWall < 0.0) run.firstHeardWall = before;
    // Before the sound starts the clock reads 0; then the filter settles.
    if (heard > 0.0 && before > run.firstHeardWall + kSettleSeconds) {
      wall.push_back(0.5 * (before + after));
      offset.push_back(heard - wall.back());
      const double sinceOnset = monitor ? monitor->secondsSinceOnset(now) : -1.0;
      if (sinceOnset >= 0.0) {
        sinkWall.push_back(wall.back());
        sinkOffset.push_back(heard - (onsetDeviceSeconds + sinceOnset));
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  run.againstWall = fitOffsets(wall, offset);
  if (monitor) run.againstSink = fitOffsets(sinkWall, sinkOffset);
  run.fellBackToWallClock = clock.failed();
  run.underruns = clock.underruns();
  clock.stop();
  std::printf("audio sync at %+.2fx over %.0f s: heard from %.3f s, %d underruns\n", rate, seconds,
              run.firstHeardWall, run.underruns);
  print("wall", run.againstWall);
  if (run.againstSink) print("sink consumed", *run.againstSink);
  return run;
}

/// What a short run's offsets may jitter about their fitted line. Against the wall clock a
/// few seconds show ~4 ms; two frames leave room for a loaded CI machine and still catch a
/// stalled start, a wrong rate or a shrinking buffer (each of which moves it by tens of
/// frames). The one frame over ten minutes is checked by the soak case.
constexpr double kShortRunJitterSeconds = 2.0 * kFrameSeconds;
/// The null sink consumes in blocks of its latency (~18 ms here), so the seconds it has
/// consumed jitter by that much about the heard seconds, which move smoothly.
constexpr double kSinkJitterSeconds = 3.0 * kFrameSeconds;

void checkInSync(const SyncRun& run, double wallJitterLimit) {
  REQUIRE_FALSE(run.fellBackToWallClock);
  REQUIRE(run.againstWall.samples > 100);
  // The sound starts within the device's buffer time (the sink never idles, see below).
  CHECK(run.firstHeardWall < 0.5);
  // Not ahead of the wall clock at the start: nothing is heard before it is played. (Later
  // it may be: a device's clock runs at its own pace, this null sink's ~37 ppm fast.)
  CHECK(run.againstWall.intercept < 0.5 * kFrameSeconds);
  // When the device ran dry the sound paused and the clock rightly with it, so the offset to
  // the wall clock moved: that run says nothing about steadiness.
  if (run.underruns > 0) {
    WARN(run.underruns << " underrun(s): the machine was too busy to feed the device");
    return;
  }
  CHECK(run.againstWall.jitter() < wallJitterLimit);
  if (run.againstSink) {
    // What is heard is what the sink consumed, which the recording learns a little late
    // (never early): heard minus recorded is small and positive, not tens of ms behind.
    const OffsetFit& sink = *run.againstSink;
    REQUIRE(sink.samples > 100);
    CHECK(sink.mean() > -0.5 * kFrameSeconds);
    CHECK(sink.mean() < 2.0 * kFrameSeconds);
    CHECK(sink.jitter() < kSinkJitterSeconds);
  }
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
  if (!server) TWH_SKIP("no PulseAudio server");
  test::studioApp();
  const QAudioDevice sink = testSink();
  REQUIRE_FALSE(sink.isNull());
  REQUIRE(sink.preferredFormat().sampleRate() == kSinkRate);

  SinkMonitor monitor(testSinkMonitor());
  REQUIRE(monitor.recording());
  const SinkKeptBusy busy(sink);
  AudioClock clock(sink);
  const auto audio = speech(40.0);
  clock.setAudio(audio);
  REQUIRE(clock.deviceName() == QLatin1String(kSinkDescription));
  // Forward at 1x and 2x, backwards at half speed: about 25 s in all. A few seconds resolve
  // drift only to about 1 ms/s (the device's count moves in steps of ~10 ms), so here the
  // offset must stay within two frames in each run; the soak case measures ten minutes.
  for (const auto& [mediaSeconds, rate, seconds] :
       {std::tuple{0.0, 1.0, 10.0}, std::tuple{5.0, 2.0, 8.0}, std::tuple{30.0, -0.5, 6.0}}) {
    INFO("rate " << rate);
    checkInSync(
        playAndMeasure(clock, *audio, mediaSeconds, rate, seconds, rate > 0.0 ? &monitor : nullptr),
        kShortRunJitterSeconds);
  }
}

TEST_CASE("the audio clock keeps time with a real device for ten minutes", "[.soak][audio]") {
  PrivatePulseAudio* server = privateServer();
  REQUIRE(server);
  test::studioApp();
  const QAudioDevice sink = testSink();
  REQUIRE_FALSE(sink.isNull());
  SinkMonitor monitor(testSinkMonitor());
  REQUIRE(monitor.recording());
  const SinkKeptBusy busy(sink);
  AudioClock clock(sink);
  const auto audio = speech(kTenMinutes + 5.0);
  clock.setAudio(audio);
  const SyncRun run = playAndMeasure(clock, *audio, 0.0, 1.0, kTenMinutes, &monitor);
  checkInSync(run, kFrameSeconds);
  // The goal: what is heard and the clock (the motion) part by under one frame.
  REQUIRE(run.againstSink);
  CHECK(run.againstSink->driftOver(kTenMinutes) < kFrameSeconds);
}
