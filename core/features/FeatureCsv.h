#pragma once

#include "core/Error.h"
#include "core/features/FeatureTrack.h"

#include <filesystem>
#include <ostream>
#include <string>

namespace twh {

/// The CSV header, in openSMILE's column names and order.
inline constexpr const char* kFeatureCsvHeader =
    "frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3";

/// Writes the header line and one line per frame: frameTime in seconds with 6 decimals,
/// the values in %e notation as openSMILE's CSV sink prints them. Stream errors are left
/// to the caller to check.
void writeFeatureCsv(std::ostream& out, const FeatureTrack& track);

/// The same CSV written atomically (a temporary file renamed over `file` once complete),
/// so a failed write never leaves a truncated file. Errors name the file.
Result<Done> writeFeatureCsvFile(const std::filesystem::path& file, const FeatureTrack& track);

/// The features of a WAV as ELAN's time-series viewer reads a linked CSV: the CSV of
/// writeFeatureCsv with its header line turned into a '#' comment (ELAN reads every other
/// line as data); its times, in seconds with a decimal point, are ELAN's "ss.ms" format.
/// Refuses an unreadable WAV, naming it.
Result<std::string> elanFeatureCsv(const std::filesystem::path& wav);

} // namespace twh
