#include "core/features/FeatureCsv.h"

#include "core/features/ExtractFeatures.h"
#include "core/io/AtomicFile.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace twh {

namespace {

constexpr std::size_t kFramesPerBlock = 4096;

// Frames [begin, end) as CSV lines.
std::string csvLines(const FeatureTrack& track, std::size_t begin, std::size_t end) {
  std::string text;
  char line[160];
  for (std::size_t i = begin; i < end; ++i) {
    const int length =
        std::snprintf(line, sizeof line, "%.6f,%e,%e,%e,%e\n", track.frameTime(i),
                      double(track.loudness[i]), double(track.alphaRatio[i]),
                      double(track.loudnessSma3[i]), double(track.alphaRatioSma3[i]));
    text.append(line, std::size_t(length));
  }
  return text;
}

template <class Sink> void writeCsv(const FeatureTrack& track, Sink&& sink) {
  sink(std::string(kFeatureCsvHeader) + "\n");
  for (std::size_t begin = 0; begin < track.size(); begin += kFramesPerBlock)
    sink(csvLines(track, begin, std::min(track.size(), begin + kFramesPerBlock)));
}

} // namespace

void writeFeatureCsv(std::ostream& out, const FeatureTrack& track) {
  writeCsv(track,
           [&](const std::string& text) { out.write(text.data(), std::streamsize(text.size())); });
}

Result<Done> writeFeatureCsvFile(const std::filesystem::path& file, const FeatureTrack& track) {
  auto out = AtomicFile::create(file);
  if (!out) return out.error();
  writeCsv(track, [&](const std::string& text) { out->write(text); });
  return out->commit();
}

Result<std::string> elanFeatureCsv(const std::filesystem::path& wav) {
  auto track = extractFeatures(wav);
  if (!track) return track.error();
  std::string csv = "#"; // ELAN reads every line not starting with '#' as data, the header too
  writeCsv(*track, [&](const std::string& text) { csv += text; });
  return csv;
}

} // namespace twh
