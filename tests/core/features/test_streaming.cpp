#include "core/features/ExtractFeatures.h"
#include "core/features/LoudnessAlphaExtractor.h"
#include "core/takes/SpeechSynthesizer.h"
#include "tests/core/features/TestAudioFiles.h"

#include <catch2/catch.hpp>
#include <sndfile.h>

using namespace twh;

TEST_CASE("chunk sizes do not change the result", "[features][streaming]") {
  const Audio audio = synthesizeSpeech(planSpeech(3.0, 7), 48000, 7);
  const std::vector<float>& speech = audio.samples;
  auto whole = extractFeatures(audio);
  REQUIRE(whole.ok());
  REQUIRE(whole->size() == 299);

  for (std::size_t chunk :
       {std::size_t(1), std::size_t(479), std::size_t(480), std::size_t(961), std::size_t(65536)}) {
    INFO("chunks of " << chunk);
    auto extractor = LoudnessAlphaExtractor::create(48000);
    REQUIRE(extractor.ok());
    for (std::size_t at = 0; at < speech.size(); at += chunk) {
      const std::size_t n = std::min(chunk, speech.size() - at);
      REQUIRE(extractor->push({speech.data() + at, n}).ok());
    }
    CHECK(extractor->samplesPushed() == std::int64_t(speech.size()));
    auto track = std::move(*extractor).finish();
    REQUIRE(track.ok());
    CHECK(track->loudness == whole->loudness);
    CHECK(track->alphaRatio == whole->alphaRatio);
    CHECK(track->loudnessSma3 == whole->loudnessSma3);
    CHECK(track->alphaRatioSma3 == whole->alphaRatioSma3);
  }
}

TEST_CASE("a file streamed through AudioReader equals the same audio in memory",
          "[features][streaming]") {
  test::TempDir dir;
  const Audio audio = synthesizeSpeech(planSpeech(4.0, 3), 44100, 3);
  test::writeWavFloat(dir / "speech.wav", 44100, 1, SF_FORMAT_FLOAT, audio.samples);
  auto fromFile = extractFeatures(dir / "speech.wav");
  auto fromMemory = extractFeatures(audio);
  REQUIRE(fromFile.ok());
  REQUIRE(fromMemory.ok());
  CHECK(fromFile->loudness == fromMemory->loudness);
  CHECK(fromFile->alphaRatio == fromMemory->alphaRatio);
}

TEST_CASE("a rejected chunk adds nothing", "[features][streaming]") {
  auto extractor = LoudnessAlphaExtractor::create(16000);
  REQUIRE(extractor.ok());
  std::vector<float> chunk(1000, 0.25f);
  REQUIRE(extractor->push(chunk).ok());
  chunk[10] = std::numeric_limits<float>::quiet_NaN();
  auto pushed = extractor->push(chunk);
  REQUIRE_FALSE(pushed.ok());
  CHECK_THAT(pushed.error().message, Catch::Matchers::Contains("sample 1010"));
  CHECK(extractor->samplesPushed() == 1000);
}
