#include "app/studio/timeline/TakeTracks.h"

#include "app/studio/timeline/FeatureCurveTrack.h"
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/timeline/TranscriptTrack.h"
#include "app/studio/timeline/WaveformTrack.h"

namespace twh::studio {

void addTakeTracks(TimelineView& timeline, const LoadedTake& take) {
  if (take.audio)
    timeline.addTrack(std::make_unique<WaveformTrack>(take.waveform, take.audio->samples,
                                                      take.audio->sampleRate));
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
