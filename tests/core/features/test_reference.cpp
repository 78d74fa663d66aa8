#include "core/features/ExtractFeatures.h"
#include "tests/core/features/TestAudioFiles.h"

#include <catch2/catch.hpp>
#include <cmath>

using namespace twh;

namespace {

// The agreement eGeMAPS users expect with openSMILE 3.0.2 (docs/reference/gemaps.md: 1e-3
// relative Loudness, 0.01 dB alphaRatio).
constexpr double kLoudnessRelative = 1e-3;
constexpr double kAlphaDb = 0.01;

void requireMatches(const FeatureTrack& ours, const test::ReferenceTrack& ref) {
  REQUIRE(ours.size() == ref.frameTime.size());
  for (std::size_t i = 0; i < ours.size(); ++i) {
    INFO("frame " << i);
    REQUIRE(ours.frameTime(i) == Approx(ref.frameTime[i]).margin(1e-6));
    REQUIRE(std::abs(ours.loudness[i] - ref.values.loudness[i]) <=
            kLoudnessRelative * std::abs(ref.values.loudness[i]));
    REQUIRE(std::abs(ours.loudnessSma3[i] - ref.values.loudnessSma3[i]) <=
            kLoudnessRelative * std::abs(ref.values.loudnessSma3[i]));
    REQUIRE(std::abs(ours.alphaRatio[i] - ref.values.alphaRatio[i]) <= kAlphaDb);
    REQUIRE(std::abs(ours.alphaRatioSma3[i] - ref.values.alphaRatioSma3[i]) <= kAlphaDb);
  }
}

} // namespace

TEST_CASE("every reference WAV agrees with openSMILE frame by frame", "[features][reference]") {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(test::gemapsDataDir())) {
    if (entry.path().extension() != ".wav") continue;
    std::filesystem::path csv = entry.path();
    csv.replace_extension(".loud_alpha.csv");
    SECTION(entry.path().filename().string()) {
      auto track = extractFeatures(entry.path());
      REQUIRE(track.ok());
      requireMatches(*track, test::readReferenceCsv(csv));
    }
    ++checked;
  }
  REQUIRE(checked >= 5);
}

TEST_CASE("digital silence gives the documented floor, not NaN", "[features][reference]") {
  auto track = extractFeatures(test::gemapsDataDir() / "silence_zero_16k.wav");
  REQUIRE(track.ok());
  for (std::size_t i = 0; i < track->size(); ++i) {
    REQUIRE(track->loudness[i] == Approx(1.033966e-3).epsilon(1e-6));
    REQUIRE(track->alphaRatio[i] == 0.0f);
    REQUIRE(track->loudnessSma3[i] == Approx(1.033966e-3).epsilon(1e-6));
  }
}
