#include "core/features/ExtractFeatures.h"
#include "core/features/GemapsFraming.h"
#include "core/takes/SpeechSynthesizer.h"

#include <catch2/catch.hpp>

using namespace twh;

TEST_CASE("frame length, step and FFT size follow the rate", "[features][framing]") {
  struct Case {
    int rate, length, step, fft;
  };
  const Case cases[] = {{8000, 160, 80, 256},    {16000, 320, 160, 512},  {22050, 441, 221, 512},
                        {44100, 882, 441, 1024}, {48000, 960, 480, 1024}, {11025, 221, 110, 256}};
  for (const Case& c : cases) {
    INFO(c.rate << " Hz");
    auto framing = GemapsFraming::forSampleRate(c.rate);
    REQUIRE(framing.ok());
    CHECK(framing->frameLength == c.length);
    CHECK(framing->frameStep == c.step);
    CHECK(framing->fftSize == c.fft);
    CHECK(framing->period().timeOf(100) == Approx(100.0 * c.step / c.rate));
  }
}

TEST_CASE("frame count drops the partial frame at the end", "[features][framing]") {
  auto framing = GemapsFraming::forSampleRate(16000);
  REQUIRE(framing.ok());
  CHECK(framing->frameCount(0) == 0);
  CHECK(framing->frameCount(319) == 0);
  CHECK(framing->frameCount(320) == 1);
  CHECK(framing->frameCount(479) == 1);
  CHECK(framing->frameCount(480) == 2);
  CHECK(framing->frameCount(32000) == 199);
}

TEST_CASE("extraction yields floor((N - L) / S) + 1 frames at common rates",
          "[features][framing]") {
  for (int rate : {8000, 16000, 22050, 44100, 48000}) {
    INFO(rate << " Hz");
    const Audio audio = synthesizeSpeech(planSpeech(1.2345, 5), rate, 5);
    auto framing = GemapsFraming::forSampleRate(rate);
    auto track = extractFeatures(audio);
    REQUIRE(track.ok());
    const auto n = std::int64_t(audio.samples.size());
    REQUIRE(std::int64_t(track->size()) == (n - framing->frameLength) / framing->frameStep + 1);
    CHECK(track->frameTime(track->size() - 1) ==
          Approx(double(track->size() - 1) * framing->frameStep / rate));
    for (std::size_t i = 0; i < track->size(); ++i) {
      REQUIRE(std::isfinite(track->loudness[i]));
      REQUIRE(std::isfinite(track->alphaRatio[i]));
      REQUIRE(track->loudness[i] > 0.0f);
    }
  }
}

TEST_CASE("rates outside 4-768 kHz are refused", "[features][framing]") {
  CHECK_FALSE(GemapsFraming::forSampleRate(3999).ok());
  CHECK_FALSE(GemapsFraming::forSampleRate(0).ok());
  CHECK_FALSE(GemapsFraming::forSampleRate(768001).ok());
  CHECK(GemapsFraming::forSampleRate(4000).ok());
}
