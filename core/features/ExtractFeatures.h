#pragma once

#include "core/Error.h"
#include "core/audio/Audio.h"
#include "core/features/FeatureTrack.h"

#include <filesystem>

namespace twh {

/// Loudness and alphaRatio (raw and _sma3) of an audio file at its own sample rate, read
/// through AudioReader in chunks, so memory is one chunk plus the track however long the
/// file. Refuses, naming the file: unreadable or empty files, rates GemapsFraming refuses,
/// audio shorter than one 20 ms frame, NaN or infinite samples.
Result<FeatureTrack> extractFeatures(const std::filesystem::path& audioFile);

/// The same for audio already in memory; errors carry no file name.
Result<FeatureTrack> extractFeatures(const Audio& audio);

} // namespace twh
