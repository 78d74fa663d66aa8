#include "core/features/ExtractFeatures.h"
#include "core/features/FeatureCsv.h"
#include "tests/core/features/TestAudioFiles.h"

#include <catch2/catch.hpp>
#include <iterator>
#include <sstream>

using namespace twh;

TEST_CASE("the CSV has openSMILE's header and reads back to the track", "[features][csv]") {
  auto track = extractFeatures(test::gemapsDataDir() / "sine1k_44k1.wav");
  REQUIRE(track.ok());
  test::TempDir dir;
  REQUIRE(writeFeatureCsvFile(dir / "out.csv", *track).ok());
  const auto back = test::readReferenceCsv(dir / "out.csv");
  REQUIRE(back.frameTime.size() == track->size());
  for (std::size_t i = 0; i < track->size(); ++i) {
    REQUIRE(back.frameTime[i] == Approx(track->frameTime(i)).margin(1e-6));
    REQUIRE(back.values.loudness[i] == Approx(track->loudness[i]).epsilon(1e-6));
    REQUIRE(back.values.alphaRatioSma3[i] == Approx(track->alphaRatioSma3[i]).epsilon(1e-6));
  }
  // Nothing but the finished file is left behind.
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()),
                      std::filesystem::directory_iterator()) == 1);

  std::ostringstream text;
  writeFeatureCsv(text, *track);
  CHECK(text.str().rfind("frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3\n0.000000,",
                         0) == 0);
}

TEST_CASE("a CSV that cannot be written is an error naming it", "[features][csv]") {
  test::TempDir dir;
  const auto file = dir / "no-such-dir" / "out.csv";
  auto written = writeFeatureCsvFile(file, FeatureTrack{});
  REQUIRE_FALSE(written.ok());
  CHECK_THAT(written.error().text(), Catch::Matchers::Contains(file.string()));
}
