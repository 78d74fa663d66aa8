#include "core/features/ExtractFeatures.h"
#include "core/features/FeatureTrack.h"
#include "tests/core/features/TestAudioFiles.h"

#include <catch2/catch.hpp>

using namespace twh;

namespace {

// A track whose columns are i, -i, 2i, i + 0.5 at frame i.
FeatureTrack rampTrack(std::size_t frames, FramePeriod period) {
  FeatureTrack track;
  track.period = period;
  for (std::size_t i = 0; i < frames; ++i) {
    track.loudness.push_back(float(i));
    track.alphaRatio.push_back(-float(i));
    track.loudnessSma3.push_back(2.0f * float(i));
    track.alphaRatioSma3.push_back(float(i) + 0.5f);
  }
  return track;
}

} // namespace

TEST_CASE("100 Hz to 10 fps averages each run of ten frames", "[features][resample]") {
  const FeatureTrack track = rampTrack(250, {160, 16000});
  const FeatureTrack out = resampleTrack(track, 10);
  REQUIRE(out.size() == 25);
  CHECK(out.period.numerator == 1);
  CHECK(out.period.denominator == 10);
  for (std::size_t j = 0; j < out.size(); ++j) {
    const float mean = 10.0f * float(j) + 4.5f;
    CHECK(out.loudness[j] == Approx(mean));
    CHECK(out.alphaRatio[j] == Approx(-mean));
    CHECK(out.loudnessSma3[j] == Approx(2.0f * mean));
    CHECK(out.alphaRatioSma3[j] == Approx(mean + 0.5f));
    CHECK(out.frameTime(j) == Approx(0.1 * double(j)));
  }
}

TEST_CASE("a partial last interval averages the frames it has", "[features][resample]") {
  const FeatureTrack out = resampleTrack(rampTrack(23, {160, 16000}), 10);
  REQUIRE(out.size() == 3);
  CHECK(out.loudness[2] == Approx(21.0)); // frames 20, 21, 22
}

TEST_CASE("100 Hz to 90 fps puts each frame in the interval holding its time",
          "[features][resample]") {
  const std::size_t frames = 1000;
  const FeatureTrack out = resampleTrack(rampTrack(frames, {160, 16000}), 90);
  REQUIRE(out.size() == 900); // floor(9.99 s * 90) + 1
  for (std::size_t j = 0; j < out.size(); ++j) {
    // Frame i (at i / 100 s) is in [j / 90, (j + 1) / 90): 90 i >= 100 j and 90 i < 100 (j + 1).
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < frames; ++i)
      if (90 * i >= 100 * j && 90 * i < 100 * (j + 1)) sum += double(i), ++count;
    INFO("target frame " << j);
    REQUIRE((count == 1 || count == 2));
    CHECK(out.loudness[j] == Approx(sum / count));
  }
}

TEST_CASE("ten minutes at 100 Hz become 54000 motion frames and 6000 model frames",
          "[features][resample]") {
  const FeatureTrack track = rampTrack(60000, {480, 48000});
  CHECK(resampleTrack(track, 90).size() == 54000);
  CHECK(resampleTrack(track, 10).size() == 6000);
}

TEST_CASE("intervals without a source frame repeat the last frame before them",
          "[features][resample]") {
  // 22.05 kHz frames come every 221 samples (10.023 ms): slightly slower than 100 Hz.
  const FeatureTrack track = rampTrack(1000, {221, 22050});
  const FeatureTrack out = resampleTrack(track, 100);
  REQUIRE(out.size() == std::size_t(999 * 221 * 100 / 22050 + 1));
  int held = 0;
  for (std::size_t j = 1; j < out.size(); ++j) {
    REQUIRE(out.loudness[j] >= out.loudness[j - 1]);
    if (out.loudness[j] == out.loudness[j - 1]) ++held;
  }
  CHECK(held == int(out.size()) - 1000);
}

TEST_CASE("resampling an extracted track averages openSMILE's frames", "[features][resample]") {
  auto track = extractFeatures(test::gemapsDataDir() / "noise_16k.wav");
  REQUIRE(track.ok());
  const auto ref = test::readReferenceCsv(test::gemapsDataDir() / "noise_16k.loud_alpha.csv");
  const FeatureTrack out = resampleTrack(*track, 10);
  REQUIRE(out.size() == 20); // 199 frames, the last at 1.98 s
  for (std::size_t j = 0; j < out.size(); ++j) {
    double loudness = 0.0, alpha = 0.0;
    const std::size_t end = std::min<std::size_t>(10 * j + 10, ref.frameTime.size());
    for (std::size_t i = 10 * j; i < end; ++i)
      loudness += ref.values.loudness[i], alpha += ref.values.alphaRatio[i];
    const double count = double(end - 10 * j);
    CHECK(out.loudness[j] == Approx(loudness / count).epsilon(1e-3));
    CHECK(out.alphaRatio[j] == Approx(alpha / count).margin(0.01));
  }
}

TEST_CASE("an empty track resamples to an empty track", "[features][resample]") {
  CHECK(resampleTrack(FeatureTrack{}, 90).size() == 0);
}
