#pragma once

#include "app/studio/timeline/TimelineTrack.h"
#include "app/studio/timeline/WaveformPyramid.h"

namespace twh::studio {

/// The audio waveform: per device pixel column (High-DPI screens get their finer columns) the min
/// and max of the samples it covers, from a WaveformPyramid (so any zoom costs the same), and a
/// line through the samples when zoomed in past one sample a pixel. Amplitude axis in full scale
/// (-1 to 1). The pyramid and its samples must outlive the track.
class WaveformTrack final : public TimelineTrack {
public:
  WaveformTrack(const WaveformPyramid& pyramid, std::span<const float> samples, int sampleRate);

  QString title() const override { return QStringLiteral("Waveform"); }
  QString unit() const override { return QStringLiteral("FS"); }
  int preferredHeight() const override { return 90; }
  void paintScale(QPainter& painter, const QRect& header) const override;
  void paint(QPainter& painter, const QRect& area, const TimelineScale& scale) const override;

private:
  const WaveformPyramid& pyramid_;
  std::span<const float> samples_;
  int sampleRate_;
};

} // namespace twh::studio
