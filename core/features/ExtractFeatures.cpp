#include "core/features/ExtractFeatures.h"

#include "core/features/LoudnessAlphaExtractor.h"

#include <vector>

namespace twh {

namespace {

constexpr std::size_t kChunkSamples = 1 << 16;

Error inFile(const std::filesystem::path& file, Error error) {
  error.file = file.string();
  return error;
}

} // namespace

Result<FeatureTrack> extractFeatures(const std::filesystem::path& audioFile) {
  auto reader = AudioReader::open(audioFile);
  if (!reader) return reader.error();
  auto extractor = LoudnessAlphaExtractor::create(reader->sampleRate());
  if (!extractor) return inFile(audioFile, extractor.error());
  std::vector<float> chunk(kChunkSamples);
  while (const std::size_t got = reader->read(chunk)) {
    auto pushed = extractor->push({chunk.data(), got});
    if (!pushed) return inFile(audioFile, pushed.error());
  }
  if (extractor->samplesPushed() == 0)
    return Error{audioFile.string(), 0, "audio file has no readable samples"};
  auto track = std::move(*extractor).finish();
  if (!track) return inFile(audioFile, track.error());
  return track;
}

Result<FeatureTrack> extractFeatures(const Audio& audio) {
  auto extractor = LoudnessAlphaExtractor::create(audio.sampleRate);
  if (!extractor) return extractor.error();
  auto pushed = extractor->push(audio.samples);
  if (!pushed) return pushed.error();
  return std::move(*extractor).finish();
}

} // namespace twh
