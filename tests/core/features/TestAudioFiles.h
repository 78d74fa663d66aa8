#pragma once

#include "core/features/FeatureTrack.h"
#include "tests/support/TempDir.h"

#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace twh::test {

/// Writes interleaved float samples (channels per frame) with libsndfile as a WAV of the
/// given subformat (SF_FORMAT_PCM_16, SF_FORMAT_PCM_24, SF_FORMAT_FLOAT, ...). Integer
/// formats receive the samples as ints already in that format's scale.
void writeWavFloat(const std::filesystem::path& file, int sampleRate, int channels, int subformat,
                   std::span<const float> interleaved);
void writeWavInt(const std::filesystem::path& file, int sampleRate, int channels, int subformat,
                 std::span<const int> interleaved);

/// The raw 16-bit samples of a mono WAV file.
std::vector<short> readWavShorts(const std::filesystem::path& file);

/// openSMILE's *.loud_alpha.csv: frameTime and the four columns (header checked).
struct ReferenceTrack {
  std::vector<double> frameTime;
  FeatureTrack values;
};
ReferenceTrack readReferenceCsv(const std::filesystem::path& file);

/// tests/data/gemaps: the reference WAVs with openSMILE's output (docs/reference/gemaps.md).
std::filesystem::path gemapsDataDir();

} // namespace twh::test
