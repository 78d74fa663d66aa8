#pragma once

#include "app/studio/PlaybackClock.h"
#include "core/audio/Audio.h"

#include <QAudioDevice>
#include <QElapsedTimer>
#include <QList>
#include <memory>

class QAudioSink;

namespace twh::studio {

class SampleFeeder;

/// A clock that plays the take's mono audio through a Qt Multimedia output device
/// (converted to the device's preferred rate, channel count and sample format by linear
/// interpolation; played at the transport's rate, backwards too) and counts the seconds
/// actually heard: samples handed to the device minus those still in its buffer. If the
/// device fails to open or stops with an error it falls back to the wall clock, so time
/// never freezes. Without audio it plays silence on the same clock.
class AudioClock final : public PlaybackClock {
public:
  explicit AudioClock(const QAudioDevice& device);
  ~AudioClock() override;

  /// The audio to play (shared with the loaded take); null plays silence.
  void setAudio(std::shared_ptr<const Audio> audio);
  QString deviceName() const { return device_.description(); }
  /// True once the device refused to play; time then comes from the wall clock.
  bool failed() const;

  void start(double mediaSeconds, double rate) override;
  void stop() override;
  double elapsedSeconds() const override;

private:
  QAudioDevice device_;
  std::unique_ptr<QAudioSink> sink_;
  std::unique_ptr<SampleFeeder> feeder_;
  std::shared_ptr<const Audio> audio_;
  QElapsedTimer wall_;
};

/// The clock playback should use: an AudioClock on the default output when `outputs` is
/// not empty, else a WallClock (the app then runs silent). Qt Multimedia's media player
/// crashes without a device, so the caller checks QMediaDevices::audioOutputs() and passes
/// it here rather than probing.
std::unique_ptr<PlaybackClock> makePlaybackClock(const QList<QAudioDevice>& outputs,
                                                 const QAudioDevice& preferred);

} // namespace twh::studio
