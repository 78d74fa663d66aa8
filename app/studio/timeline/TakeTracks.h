#pragma once

#include "app/studio/take/LoadedTake.h"

namespace twh::studio {

class TimelineView;

/// Adds the tracks a loaded take has: waveform, loudness and alpha ratio (smoothed, as
/// the models see them) when it has audio (else a row saying there is none and how to pair
/// it), words when it has a transcript. The take must
/// outlive the tracks.
void addTakeTracks(TimelineView& timeline, const LoadedTake& take);

} // namespace twh::studio
