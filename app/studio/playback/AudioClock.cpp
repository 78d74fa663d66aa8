#include "app/studio/playback/AudioClock.h"

#include <QAudioSink>
#include <QIODevice>
#include <QObject>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace twh::studio {

/// Makes device frames from mono samples starting at a source position and advancing by
/// rate * sourceRate / deviceRate per frame.
class SampleFeeder {
public:
  explicit SampleFeeder(const QAudioFormat& format) : format_(format) {}

  void reset(std::shared_ptr<const Audio> audio, double mediaSeconds, double rate) {
    audio_ = std::move(audio);
    const int sourceRate = audio_ ? audio_->sampleRate : format_.sampleRate();
    position_ = mediaSeconds * sourceRate;
    step_ = rate * double(sourceRate) / double(format_.sampleRate());
  }

  /// Appends `frames` device frames to `out`.
  void append(QByteArray& out, qint64 frames) {
    const int channels = format_.channelCount();
    const int sampleBytes = format_.bytesPerSample();
    const qsizetype first = out.size();
    out.resize(first + frames * format_.bytesPerFrame());
    char* data = out.data() + first;
    for (qint64 f = 0; f < frames; ++f) {
      const float value = sampleAt(position_);
      position_ += step_;
      for (int c = 0; c < channels; ++c, data += sampleBytes)
        write(value, data);
    }
  }

private:
  float sampleAt(double position) const {
    if (!audio_ || position < 0.0) return 0.0f;
    const auto& samples = audio_->samples;
    const auto index = std::size_t(position);
    if (index + 1 >= samples.size()) return 0.0f;
    const float fraction = float(position - double(index));
    return samples[index] + fraction * (samples[index + 1] - samples[index]);
  }
  void write(float value, char* out) const {
    value = std::clamp(value, -1.0f, 1.0f);
    switch (format_.sampleFormat()) {
    case QAudioFormat::UInt8: {
      const auto v = static_cast<unsigned char>(std::lround(value * 127.0f) + 128);
      std::memcpy(out, &v, 1);
      break;
    }
    case QAudioFormat::Int16: {
      const auto v = static_cast<qint16>(std::lround(value * 32767.0f));
      std::memcpy(out, &v, 2);
      break;
    }
    case QAudioFormat::Int32: {
      const auto v = static_cast<qint32>(std::llround(double(value) * 2147483647.0));
      std::memcpy(out, &v, 4);
      break;
    }
    default:
      std::memcpy(out, &value, 4);
      break;
    }
  }

  QAudioFormat format_;
  std::shared_ptr<const Audio> audio_;
  double position_ = 0.0;
  double step_ = 1.0;
};

namespace {

/// The device buffer asked for (PulseAudio grants about three quarters): room for the GUI
/// thread to be late with the next top-up without the device running dry.
constexpr qint64 kBufferMicroseconds = 100000;
constexpr int kTopUpMilliseconds = 10;

QAudioFormat outputFormat(const QAudioDevice& device) {
  QAudioFormat format = device.preferredFormat();
  if (format.sampleFormat() == QAudioFormat::Unknown) format.setSampleFormat(QAudioFormat::Float);
  if (format.sampleRate() <= 0) format.setSampleRate(48000);
  if (format.channelCount() <= 0) format.setChannelCount(2);
  return format;
}

} // namespace

AudioClock::AudioClock(const QAudioDevice& device)
    : device_(device), format_(outputFormat(device)),
      sink_(std::make_unique<QAudioSink>(device, format_)),
      feeder_(std::make_unique<SampleFeeder>(format_)) {
  topUpTimer_.setInterval(kTopUpMilliseconds);
  topUpTimer_.setTimerType(Qt::PreciseTimer);
  QObject::connect(&topUpTimer_, &QTimer::timeout, &topUpTimer_, [this] { topUp(); });
  QObject::connect(sink_.get(), &QAudioSink::stateChanged, sink_.get(), [this] {
    if (output_ && sink_->error() == QAudio::UnderrunError) ++underruns_;
  });
}

AudioClock::~AudioClock() {
  stop();
}

void AudioClock::setAudio(std::shared_ptr<const Audio> audio) {
  audio_ = std::move(audio);
}

bool AudioClock::failed() const {
  return sink_->error() == QAudio::OpenError || sink_->error() == QAudio::FatalError;
}

void AudioClock::start(double mediaSeconds, double rate) {
  stop();
  feeder_->reset(audio_, mediaSeconds, rate);
  // Qt keeps the size the server granted last time, a quarter less than asked: ask afresh.
  sink_->setBufferSize(format_.bytesForDuration(kBufferMicroseconds));
  // Push mode: Qt's pull mode hands over whole 20 ms periods only, so a buffer that is not a
  // multiple of them never fills to the level at which PulseAudio starts playing.
  output_ = sink_->start();
  heard_ = {};
  underruns_ = 0;
  wall_.start();
  topUp();
  topUpTimer_.start();
}

void AudioClock::stop() {
  topUpTimer_.stop();
  sink_->stop();
  output_ = nullptr;
  pending_.clear();
  wall_.invalidate();
}

double AudioClock::wallSeconds() const {
  return double(wall_.nsecsElapsed()) * 1e-9;
}

double AudioClock::deviceHeardSeconds() const {
  return double(sink_->processedUSecs()) * 1e-6;
}

void AudioClock::topUp() {
  if (!output_ || failed()) return;
  // PulseAudio takes whole frames only.
  const qint64 frameBytes = format_.bytesPerFrame();
  const qint64 room = sink_->bytesFree() / frameBytes * frameBytes;
  if (pending_.size() < room) feeder_->append(pending_, (room - pending_.size()) / frameBytes);
  const qint64 written =
      output_->write(pending_.constData(), std::min<qint64>(room, pending_.size()));
  if (written > 0) pending_.remove(0, written);
  heard_.addReading(wallSeconds(), deviceHeardSeconds());
}

double AudioClock::elapsedSeconds() const {
  if (!wall_.isValid()) return 0.0;
  if (failed()) return wallSeconds();
  return heard_.heardAt(wallSeconds());
}

std::unique_ptr<PlaybackClock> makePlaybackClock(const QList<QAudioDevice>& outputs,
                                                 const QAudioDevice& preferred) {
  if (outputs.isEmpty()) return std::make_unique<WallClock>();
  return std::make_unique<AudioClock>(preferred.isNull() ? outputs.front() : preferred);
}

} // namespace twh::studio
