#include "core/features/ExtractFeatures.h"
#include "tests/core/features/TestAudioFiles.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <sndfile.h>

using namespace twh;
using Catch::Matchers::Contains;

namespace {

std::string errorOf(const std::filesystem::path& file) {
  auto track = extractFeatures(file);
  REQUIRE_FALSE(track.ok());
  const std::string text = track.error().text();
  CHECK_THAT(text, Contains(file.string()));
  return text;
}

} // namespace

TEST_CASE("unreadable audio is refused naming the file", "[features][errors]") {
  test::TempDir dir;
  errorOf(dir / "missing.wav");
  std::ofstream(dir / "text.wav") << "not a wave file\n";
  errorOf(dir / "text.wav");
}

TEST_CASE("a WAV without samples is refused", "[features][errors]") {
  test::TempDir dir;
  test::writeWavInt(dir / "empty.wav", 16000, 1, SF_FORMAT_PCM_16, {});
  CHECK_THAT(errorOf(dir / "empty.wav"), Contains("no samples"));
}

TEST_CASE("audio shorter than one 20 ms frame is refused", "[features][errors]") {
  test::TempDir dir;
  test::writeWavInt(dir / "short.wav", 16000, 1, SF_FORMAT_PCM_16, std::vector<int>(319, 100));
  const std::string text = errorOf(dir / "short.wav");
  CHECK_THAT(text, Contains("319 samples"));
  CHECK_THAT(text, Contains("20 ms"));

  test::writeWavInt(dir / "one.wav", 16000, 1, SF_FORMAT_PCM_16, std::vector<int>(320, 100));
  auto track = extractFeatures(dir / "one.wav");
  REQUIRE(track.ok());
  CHECK(track->size() == 1);
}

TEST_CASE("NaN and infinite samples are refused with their position", "[features][errors]") {
  test::TempDir dir;
  for (float bad :
       {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::vector<float> samples(16000, 0.1f);
    samples[8000] = bad;
    test::writeWavFloat(dir / "bad.wav", 16000, 1, SF_FORMAT_FLOAT, samples);
    const std::string text = errorOf(dir / "bad.wav");
    CHECK_THAT(text, Contains("sample 8000"));
    CHECK_THAT(text, Contains("0.500 s"));
  }
}

TEST_CASE("sample rates below 4 kHz are refused", "[features][errors]") {
  test::TempDir dir;
  test::writeWavInt(dir / "low.wav", 2000, 1, SF_FORMAT_PCM_16, std::vector<int>(4000, 100));
  CHECK_THAT(errorOf(dir / "low.wav"), Contains("2000 Hz"));
}

TEST_CASE("a silent passage inside audio gives the floor values, not NaN", "[features][errors]") {
  test::TempDir dir;
  std::vector<short> shorts = test::readWavShorts(test::gemapsDataDir() / "noise_16k.wav");
  std::vector<int> masked(shorts.begin(), shorts.end());
  std::fill(masked.begin() + 8000, masked.begin() + 24000, 0); // 0.5 s - 1.5 s
  test::writeWavInt(dir / "masked.wav", 16000, 1, SF_FORMAT_PCM_16, masked);
  auto track = extractFeatures(dir / "masked.wav");
  REQUIRE(track.ok());
  for (std::size_t i = 0; i < track->size(); ++i) {
    REQUIRE(std::isfinite(track->loudness[i]));
    REQUIRE(std::isfinite(track->alphaRatio[i]));
    REQUIRE(std::isfinite(track->loudnessSma3[i]));
    REQUIRE(std::isfinite(track->alphaRatioSma3[i]));
  }
  for (std::size_t i = 50; i <= 148; ++i) { // frames [160 i, 160 i + 320) inside the zeros
    CHECK(track->loudness[i] == Approx(1.033966e-3).epsilon(1e-6));
    CHECK(track->alphaRatio[i] == 0.0f);
  }
  CHECK(track->loudness[20] > 1.0f);
}
