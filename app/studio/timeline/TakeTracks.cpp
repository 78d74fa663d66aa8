#include "app/studio/timeline/TakeTracks.h"

#include "app/studio/timeline/FeatureCurveTrack.h"
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/timeline/TranscriptTrack.h"
#include "app/studio/timeline/WaveformTrack.h"

#include <QObject>
#include <QPainter>

namespace twh::studio {
namespace {

/// A row that says why the take's audio rows are missing, and how to add them.
class NoAudioTrack final : public TimelineTrack {
public:
  QString title() const override { return QObject::tr("Audio"); }
  int preferredHeight() const override { return 36; }
  void paintScale(QPainter&, const QRect&) const override {}
  void paint(QPainter& painter, const QRect& area, const TimelineScale&) const override {
    painter.setPen(timelineColors::kDimText);
    painter.drawText(area.adjusted(8, 0, -8, 0), Qt::AlignLeft | Qt::AlignVCenter,
                     QObject::tr("No audio is paired with this take, so there is no waveform, "
                                 "loudness or alpha ratio: File > Pair Audio... adds a WAV."));
  }
};

} // namespace

void addTakeTracks(TimelineView& timeline, const LoadedTake& take) {
  if (take.audio)
    timeline.addTrack(std::make_unique<WaveformTrack>(take.waveform, take.audio->samples,
                                                      take.audio->sampleRate));
  else
    timeline.addTrack(std::make_unique<NoAudioTrack>());
  if (take.features) {
    const FeatureTrack& features = *take.features;
    timeline.addTrack(std::make_unique<FeatureCurveTrack>(
        QObject::tr("Loudness"), QStringLiteral("sone"), features.loudnessSma3, features.period,
        timelineColors::kLoudness, true));
    timeline.addTrack(std::make_unique<FeatureCurveTrack>(
        QObject::tr("Alpha ratio"), QStringLiteral("dB"), features.alphaRatioSma3, features.period,
        timelineColors::kAlpha, false));
  }
  if (!take.words.empty()) timeline.addTrack(std::make_unique<TranscriptTrack>(take.words));
}

} // namespace twh::studio
