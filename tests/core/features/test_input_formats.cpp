#include "core/features/ExtractFeatures.h"
#include "tests/core/features/TestAudioFiles.h"

#include <catch2/catch.hpp>
#include <sndfile.h>

using namespace twh;

namespace {

void requireIdentical(const FeatureTrack& a, const FeatureTrack& b) {
  REQUIRE(a.size() == b.size());
  CHECK(a.loudness == b.loudness);
  CHECK(a.alphaRatio == b.alphaRatio);
  CHECK(a.loudnessSma3 == b.loudnessSma3);
  CHECK(a.alphaRatioSma3 == b.alphaRatioSma3);
}

FeatureTrack extract(const std::filesystem::path& file) {
  auto track = extractFeatures(file);
  INFO(file.string());
  if (!track) FAIL(track.error().text());
  return *track;
}

} // namespace

TEST_CASE("24-bit, float and stereo WAVs of the same signal give the same features",
          "[features][formats]") {
  test::TempDir dir;
  for (const char* name : {"noise_16k", "sine1k_16k"}) {
    const auto source = test::gemapsDataDir() / (std::string(name) + ".wav");
    const std::vector<short> shorts = test::readWavShorts(source);
    const FeatureTrack reference = extract(source);

    SECTION(std::string(name) + " as 24-bit PCM") {
      std::vector<int> ints(shorts.begin(), shorts.end());
      for (int& v : ints)
        v *= 256;
      test::writeWavInt(dir / "pcm24.wav", 16000, 1, SF_FORMAT_PCM_24, ints);
      requireIdentical(extract(dir / "pcm24.wav"), reference);
    }
    SECTION(std::string(name) + " as 32-bit float") {
      std::vector<float> floats;
      for (short v : shorts)
        floats.push_back(float(v) / 32767.0f);
      test::writeWavFloat(dir / "float.wav", 16000, 1, SF_FORMAT_FLOAT, floats);
      requireIdentical(extract(dir / "float.wav"), reference);
    }
    SECTION(std::string(name) + " as 16-bit stereo with equal channels") {
      std::vector<int> stereo;
      for (short v : shorts)
        stereo.insert(stereo.end(), {v, v});
      test::writeWavInt(dir / "stereo.wav", 16000, 2, SF_FORMAT_PCM_16, stereo);
      requireIdentical(extract(dir / "stereo.wav"), reference);
    }
  }
}

TEST_CASE("stereo is mixed down to the mean of its channels", "[features][formats]") {
  test::TempDir dir;
  const std::vector<short> noise = test::readWavShorts(test::gemapsDataDir() / "noise_16k.wav");
  const std::vector<short> sine = test::readWavShorts(test::gemapsDataDir() / "sine1k_16k.wav");
  REQUIRE(noise.size() == sine.size());
  std::vector<float> stereo;
  std::vector<float> mean;
  for (std::size_t i = 0; i < noise.size(); ++i) {
    const float left = float(noise[i]) / 32767.0f;
    const float right = float(sine[i]) / 32767.0f;
    stereo.insert(stereo.end(), {left, right});
    mean.push_back((left + right) / 2.0f);
  }
  test::writeWavFloat(dir / "stereo.wav", 16000, 2, SF_FORMAT_FLOAT, stereo);
  test::writeWavFloat(dir / "mean.wav", 16000, 1, SF_FORMAT_FLOAT, mean);
  const FeatureTrack mixed = extract(dir / "stereo.wav");
  requireIdentical(mixed, extract(dir / "mean.wav"));
  // Neither channel alone: the mix is its own signal.
  CHECK(mixed.loudness != extract(test::gemapsDataDir() / "noise_16k.wav").loudness);
}
