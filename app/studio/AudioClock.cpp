#include "app/studio/AudioClock.h"

#include <QAudioSink>
#include <QIODevice>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace twh::studio {

/// Pull-mode source for QAudioSink: produces device frames from mono samples starting at a
/// source position and advancing by rate * sourceRate / deviceRate per frame.
class SampleFeeder final : public QIODevice {
public:
  SampleFeeder(const QAudioFormat& format) : format_(format) {}

  void reset(std::shared_ptr<const Audio> audio, double mediaSeconds, double rate) {
    audio_ = std::move(audio);
    const int sourceRate = audio_ ? audio_->sampleRate : format_.sampleRate();
    position_ = mediaSeconds * sourceRate;
    step_ = rate * double(sourceRate) / double(format_.sampleRate());
  }
  bool isSequential() const override { return true; }
  qint64 bytesAvailable() const override { return 1 << 16; }

protected:
  qint64 readData(char* data, qint64 maxSize) override {
    const int frameBytes = format_.bytesPerFrame();
    const qint64 frames = maxSize / frameBytes;
    const int channels = format_.channelCount();
    const int sampleBytes = format_.bytesPerSample();
    char* out = data;
    for (qint64 f = 0; f < frames; ++f) {
      const float value = sampleAt(position_);
      position_ += step_;
      for (int c = 0; c < channels; ++c, out += sampleBytes)
        write(value, out);
    }
    return frames * frameBytes;
  }
  qint64 writeData(const char*, qint64) override { return -1; }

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

QAudioFormat outputFormat(const QAudioDevice& device) {
  QAudioFormat format = device.preferredFormat();
  if (format.sampleFormat() == QAudioFormat::Unknown) format.setSampleFormat(QAudioFormat::Float);
  if (format.sampleRate() <= 0) format.setSampleRate(48000);
  if (format.channelCount() <= 0) format.setChannelCount(2);
  return format;
}

} // namespace

AudioClock::AudioClock(const QAudioDevice& device) : device_(device) {
  const QAudioFormat format = outputFormat(device);
  sink_ = std::make_unique<QAudioSink>(device, format);
  sink_->setBufferSize(format.bytesForDuration(60000));
  feeder_ = std::make_unique<SampleFeeder>(format);
  feeder_->open(QIODevice::ReadOnly);
}

AudioClock::~AudioClock() {
  sink_->stop();
}

void AudioClock::setAudio(std::shared_ptr<const Audio> audio) {
  audio_ = std::move(audio);
}

bool AudioClock::failed() const {
  return sink_->error() == QAudio::OpenError || sink_->error() == QAudio::FatalError;
}

void AudioClock::start(double mediaSeconds, double rate) {
  sink_->stop();
  sink_->reset();
  feeder_->reset(audio_, mediaSeconds, rate);
  wall_.start();
  sink_->start(feeder_.get());
}

void AudioClock::stop() {
  sink_->stop();
  wall_.invalidate();
}

double AudioClock::elapsedSeconds() const {
  if (!wall_.isValid()) return 0.0;
  if (failed()) return double(wall_.nsecsElapsed()) * 1e-9;
  const QAudioFormat format = sink_->format();
  const qint64 buffered = std::max<qint64>(sink_->bufferSize() - sink_->bytesFree(), 0);
  const double played =
      double(sink_->processedUSecs()) * 1e-6 - double(format.durationForBytes(buffered)) * 1e-6;
  return std::max(played, 0.0);
}

std::unique_ptr<PlaybackClock> makePlaybackClock(const QList<QAudioDevice>& outputs,
                                                 const QAudioDevice& preferred) {
  if (outputs.isEmpty()) return std::make_unique<WallClock>();
  return std::make_unique<AudioClock>(preferred.isNull() ? outputs.front() : preferred);
}

} // namespace twh::studio
