#include "AnnotationSamples.h"

#include "core/annotations/TierTemplates.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <random>
#include <unistd.h>

namespace twh::test {

AnnotationDocument richDocument() {
  AnnotationDocument document;
  Tier phases = *tierFromTemplate("gesture phase");
  phases.participant = "deep101";
  phases.intervals = {{0, 400, "rest", ""},
                      {400, 900, "preparation", "fast, \"snappy\" start"},
                      {900, 1311, "stroke", "beat\nwith a second line"},
                      {1311, 1500, "hold", ""},
                      {1700, 2100, "retraction", ""}};
  REQUIRE(document.addTier(phases));
  Tier hands = *tierFromTemplate("handedness");
  hands.participant = "deep101";
  hands.intervals = {{400, 2100, "both", ""}};
  REQUIRE(document.addTier(hands));
  Tier quality = *tierFromTemplate("capture quality");
  quality.intervals = {{1200, 1256, "marker swap", "RightHand, frames 108-113"},
                       {3000, 3011, "occlusion", ""}};
  REQUIRE(document.addTier(quality));
  Tier words{
      "words, spoken",
      "shallow6",
      std::nullopt,
      {{10, 250, "Grüße", ""}, {250, 260, "", "gap filler"}, {300, 777, "naïve «quote»", ""}}};
  REQUIRE(document.addTier(words));
  REQUIRE(document.addTier(Tier{"empty", "", std::nullopt, {}}));
  return document;
}

ScratchDir::ScratchDir() {
  std::random_device entropy;
  path_ = std::filesystem::temp_directory_path() /
          ("twh-annotations-" + std::to_string(::getpid()) + "-" + std::to_string(entropy()));
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

int checkMalformedCorpus(const std::string& folder, const std::string& extension,
                         const std::function<std::string(const std::filesystem::path&)>& read) {
  const auto dir = std::filesystem::path(TWH_TEST_DATA) / "malformed" / folder;
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != extension) continue;
    const auto expectedPath = std::filesystem::path(entry.path()).replace_extension(".expected");
    INFO(entry.path().filename().string());
    REQUIRE(std::filesystem::exists(expectedPath));
    std::string expected = readFile(expectedPath);
    while (!expected.empty() && expected.back() == '\n')
      expected.pop_back();
    CHECK(read(entry.path()) == entry.path().string() + expected);
    ++checked;
  }
  return checked;
}

} // namespace twh::test
