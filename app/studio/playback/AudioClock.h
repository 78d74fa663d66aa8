#pragma once

#include "app/studio/playback/HeardTimeFilter.h"
#include "app/studio/playback/PlaybackClock.h"
#include "core/audio/Audio.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QByteArray>
#include <QElapsedTimer>
#include <QList>
#include <QTimer>
#include <memory>

class QAudioSink;
class QIODevice;

namespace twh::studio {

class SampleFeeder;

/// A clock that plays the take's mono audio through a Qt Multimedia output device
/// (converted to the device's preferred rate, channel count and sample format by linear
/// interpolation; played at the transport's rate, backwards too) and counts the seconds
/// actually heard: the device's playback time (QAudioSink::processedUSecs, which through
/// PulseAudio is what the server has read minus its sink's latency: the sample being heard
/// now), steadied by a HeardTimeFilter. It tops the device's buffer up itself every few
/// milliseconds, on the thread it lives on. If the device fails to open or stops with an error it
/// falls back to the wall clock, so time never freezes. Without audio it plays silence on the same
/// clock.
class AudioClock final : public PlaybackClock {
public:
  explicit AudioClock(const QAudioDevice& device);
  ~AudioClock() override;

  /// The audio to play (shared with the loaded take); null plays silence.
  void setAudio(std::shared_ptr<const Audio> audio);
  QString deviceName() const { return device_.description(); }
  /// True once the device refused to play; time then comes from the wall clock.
  bool failed() const;
  /// How often the device ran dry since the last start (the GUI thread was late): the sound
  /// stopped for a moment and the clock with it.
  int underruns() const { return underruns_; }

  void start(double mediaSeconds, double rate) override;
  void stop() override;
  double elapsedSeconds() const override;

private:
  double wallSeconds() const;
  /// The device's own count of seconds heard (coarse, see HeardTimeFilter). Not minus the
  /// bytes still buffered: they are already left out, and taking them off again put the
  /// motion ~70 ms behind the sound (test_audio_sync records the sink to check).
  double deviceHeardSeconds() const;
  /// Hands the device as many samples as its buffer has room for, then reads its count.
  void topUp();

  QAudioDevice device_;
  QAudioFormat format_;
  std::unique_ptr<QAudioSink> sink_;
  QIODevice* output_ = nullptr; ///< the sink's, while playing
  std::unique_ptr<SampleFeeder> feeder_;
  QByteArray pending_; ///< made but not yet taken by the device
  std::shared_ptr<const Audio> audio_;
  QElapsedTimer wall_;
  QTimer topUpTimer_;
  HeardTimeFilter heard_;
  int underruns_ = 0;
};

/// The clock playback should use: an AudioClock on the default output when `outputs` is
/// not empty, else a WallClock (the app then runs silent). Qt Multimedia's media player
/// crashes without a device, so the caller checks QMediaDevices::audioOutputs() and passes
/// it here rather than probing.
std::unique_ptr<PlaybackClock> makePlaybackClock(const QList<QAudioDevice>& outputs,
                                                 const QAudioDevice& preferred);

} // namespace twh::studio
