#include "AnnotationSamples.h"
#include "core/annotations/EafFormat.h"
#include "core/features/FeatureCsv.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/support/MalformedCorpus.h"
#include "tests/support/TempDir.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace twh;
namespace fs = std::filesystem;

namespace {

const fs::path kEafData = fs::path(TWH_TEST_DATA) / "eaf";

/// Validates a file against the official EAF 3.0 schema with xmllint; returns its stderr
/// and sets `valid`.
std::string validateWithXmllint(const fs::path& eaf, bool& valid) {
  const fs::path log = fs::path(eaf).concat(".xmllint.log");
  const std::string command = "xmllint --noout --schema '" + (kEafData / "EAFv3.0.xsd").string() +
                              "' '" + eaf.string() + "' 2> '" + log.string() + "'";
  const int status = std::system(command.c_str());
  valid = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::string output = test::readText(log);
  fs::remove(log);
  return output;
}

/// The document with what EAF keeps: everything (tiers, participants, vocabularies, notes).
void requireSameDocument(const AnnotationDocument& got, const AnnotationDocument& expected) {
  REQUIRE(got.tiers().size() == expected.tiers().size());
  for (std::size_t t = 0; t < got.tiers().size(); ++t) {
    INFO("tier " << expected.tier(t).name);
    CHECK(got.tier(t) == expected.tier(t));
  }
}

} // namespace

TEST_CASE("xmllint is installed (scripts/install-deps: libxml2-utils)") {
  bool valid = false;
  validateWithXmllint(kEafData / "sample_3.0.eaf", valid);
  REQUIRE(valid);
}

TEST_CASE("an exported EAF validates against EAFv3.0.xsd and re-imports unchanged") {
  test::TempDir dir;
  const AnnotationDocument document = test::richDocument();
  const fs::path eaf = dir / "take1.eaf";
  auto written = writeEaf(eaf, document, std::nullopt);
  REQUIRE(written);
  CHECK_FALSE(written->featuresCsv);
  bool valid = false;
  const std::string log = validateWithXmllint(eaf, valid);
  INFO(log);
  CHECK(valid);

  auto imported = readEaf(eaf);
  REQUIRE(imported);
  CHECK(imported->skipped.empty());
  CHECK(imported->adjusted.empty());
  requireSameDocument(imported->document, document);

  // EAF -> model -> EAF gives the same file (bar the date).
  const EafLinks links{"", "", "", "", "2024-01-01T00:00:00Z"};
  CHECK(annotationsToEaf(imported->document, links) == annotationsToEaf(document, links));
}

TEST_CASE(
    "the export declares media, the linked feature CSV and the vocabularies in EAF 3.0 form") {
  test::TempDir dir;
  DemoTakeOptions options;
  options.seconds = 2.0;
  auto take = writeDemoTake(dir.path(), options);
  REQUIRE(take);
  const fs::path eaf = dir / "out" / "take1.eaf";
  fs::create_directories(eaf.parent_path());
  auto features = elanFeatureCsv(take->wav);
  REQUIRE(features);
  auto written = writeEaf(eaf, test::richDocument(), EafMedia{take->wav, *features});
  REQUIRE(written);
  REQUIRE(written->featuresCsv);
  CHECK(*written->featuresCsv == dir / "out" / "take1.features.csv");
  bool valid = false;
  const std::string log = validateWithXmllint(eaf, valid);
  INFO(log);
  CHECK(valid);

  const std::string text = test::readText(eaf);
  CHECK_THAT(text, Catch::Contains(
                       "MIME_TYPE=\"audio/x-wav\" RELATIVE_MEDIA_URL=\"../take1_deep101.wav\""));
  CHECK_THAT(text, Catch::Contains("MEDIA_URL=\"" + fileUrl(take->wav) + "\""));
  CHECK_THAT(text, Catch::Contains(
                       "<LINKED_FILE_DESCRIPTOR LINK_URL=\"" + fileUrl(*written->featuresCsv) +
                       "\" MIME_TYPE=\"text/plain\" RELATIVE_LINK_URL=\"./take1.features.csv\""));
  CHECK_THAT(text, Catch::Contains("<CONTROLLED_VOCABULARY CV_ID=\"gesture phase\">"));
  CHECK_THAT(text, Catch::Contains("<CV_ENTRY_ML CVE_ID=\"cveid2\">\n            <CVE_VALUE "
                                   "LANG_REF=\"und\">stroke</CVE_VALUE>"));
  CHECK_THAT(text, Catch::Contains("CVE_REF=\"cveid2\""));
  CHECK_THAT(text, Catch::Contains("TIME_SLOT_ID=\"ts1\" TIME_VALUE=\"0\""));

  // The CSV as ELAN's time-series reader takes it: '#' lines are comments, the delimiter is
  // a comma, and a time with a decimal point is read as seconds.
  std::ifstream csv(*written->featuresCsv);
  std::string line;
  std::getline(csv, line);
  CHECK(line == "#frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3");
  std::vector<long> timesMs;
  while (std::getline(csv, line)) {
    REQUIRE_FALSE(line.starts_with("#"));
    const std::string time = line.substr(0, line.find(','));
    REQUIRE(time.find('.') != std::string::npos);
    timesMs.push_back(long(1000 * std::stod(time) + 0.5));
    CHECK(std::count(line.begin(), line.end(), ',') == 4);
  }
  REQUIRE(timesMs.size() > 150);
  CHECK(timesMs[0] == 0);
  for (std::size_t i = 1; i < timesMs.size(); ++i)
    CHECK(timesMs[i] - timesMs[i - 1] == 10);
}

TEST_CASE("vocabularies named like the export's own linguistic types keep every type id "
          "unique") {
  test::TempDir dir;
  AnnotationDocument document;
  REQUIRE(document.addTier(Tier{"plain", "", std::nullopt, {{0, 100, "a", "a note"}}}));
  REQUIRE(document.addTier(
      Tier{"first", "", Vocabulary{"default-lt", {"x", "y"}}, {{0, 100, "x", ""}}}));
  REQUIRE(document.addTier(
      Tier{"second", "", Vocabulary{"twh-note", {"p", "q"}}, {{200, 300, "q", "why q"}}}));
  const fs::path eaf = dir / "ids.eaf";
  REQUIRE(writeEaf(eaf, document, std::nullopt));
  bool valid = false;
  const std::string log = validateWithXmllint(eaf, valid);
  INFO(log);
  CHECK(valid);
  const std::string text = test::readText(eaf);
  for (const std::string id : {"default-lt", "twh-note"}) {
    std::size_t count = 0;
    for (std::size_t at = text.find("LINGUISTIC_TYPE_ID=\"" + id + "\""); at != std::string::npos;
         at = text.find("LINGUISTIC_TYPE_ID=\"" + id + "\"", at + 1))
      ++count;
    CHECK(count == 1);
  }
  auto imported = readEaf(eaf);
  REQUIRE(imported);
  REQUIRE(imported->document.tiers().size() == 3);
  // Each tier keeps its labels, notes and entries; a vocabulary that took a reserved name
  // is numbered, as two different vocabularies of one name are.
  CHECK(imported->document.tier(0) == document.tier(0));
  CHECK(imported->document.tier(1).intervals == document.tier(1).intervals);
  REQUIRE(imported->document.tier(1).vocabulary);
  CHECK(imported->document.tier(1).vocabulary->name == "default-lt 2");
  CHECK(imported->document.tier(1).vocabulary->entries == document.tier(1).vocabulary->entries);
  CHECK(imported->document.tier(2).intervals == document.tier(2).intervals);
  REQUIRE(imported->document.tier(2).vocabulary);
  CHECK(imported->document.tier(2).vocabulary->name == "twh-note 2");
}

TEST_CASE("a missing WAV is refused and nothing is written") {
  test::TempDir dir;
  auto features = elanFeatureCsv(dir / "missing.wav"); // what writeEaf's callers call first
  REQUIRE_FALSE(features);
  CHECK_THAT(features.error().text(), Catch::Contains("missing.wav"));
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("the real ELAN sample imports its time-aligned tiers and reports the rest") {
  auto imported = readEaf(kEafData / "sample_3.0.eaf");
  REQUIRE(imported);
  const AnnotationDocument& document = imported->document;
  REQUIRE(document.tiers().size() == 4);
  CHECK(document.tier(0).name == "text");
  CHECK(document.tier(0).intervals.size() == 399);
  CHECK(document.tier(0).intervals[0] == Interval{2000, 5000, "The quick brown fox 001", ""});
  CHECK(document.tier(1).name == "words-timesub");
  CHECK(document.tier(1).intervals.size() == 1995);
  CHECK(document.tier(2).name == "gestures");
  CHECK(document.tier(2).intervals.size() == 1197);
  CHECK(document.tier(3).name == "gest_included");
  CHECK(document.tier(3).intervals.size() == 1197);

  // The time subdivision: five words spread over their sentence, boundaries interpolated.
  const auto& words = document.tier(1).intervals;
  CHECK(words[0] == Interval{2000, 2470, "The", ""});
  CHECK(words[4].endMs == 5000);
  for (std::size_t i = 1; i < words.size(); ++i)
    CHECK(words[i].startMs >= words[i - 1].endMs);

  // The gesture vocabulary comes in English, the language of its first values.
  REQUIRE(document.tier(2).vocabulary);
  CHECK(document.tier(2).vocabulary->name == "Gesture");
  CHECK(document.tier(2).vocabulary->entries ==
        std::vector<std::string>{"prep", "hold", "stroke", "retr"});
  CHECK(document.tier(2).intervals[0] == Interval{1800, 2400, "prep", ""});

  CHECK(
      imported->skipped ==
      std::vector<std::string>{
          "tier 'words-symsub' (Symbolic_Subdivision of 'text'): 1995 reference annotations",
          "tier 'words-pos' (Symbolic_Association of 'words-symsub'): 1995 reference annotations"});
  CHECK_THAT(imported->adjusted, Catch::VectorContains(std::string(
                                     "tier 'words-timesub' imported as an independent tier (it was "
                                     "Time_Subdivision of 'text')")));
  CHECK_THAT(imported->adjusted, Catch::VectorContains(std::string(
                                     "tier 'words-timesub': 1965 annotations with unaligned "
                                     "boundaries, spread evenly between aligned ones")));
}

TEST_CASE("the ELAN sample survives EAF -> model -> EAF: tiers, intervals and vocabularies kept") {
  auto first = readEaf(kEafData / "sample_3.0.eaf");
  REQUIRE(first);
  test::TempDir dir;
  REQUIRE(writeEaf(dir / "again.eaf", first->document, std::nullopt));
  bool valid = false;
  const std::string log = validateWithXmllint(dir / "again.eaf", valid);
  INFO(log);
  CHECK(valid);
  auto second = readEaf(dir / "again.eaf");
  REQUIRE(second);
  CHECK(second->skipped.empty());
  requireSameDocument(second->document, first->document);
}

TEST_CASE("every malformed EAF is refused with its expected message") {
  const int checked = test::checkMalformedCorpus(
      "eaf", ".eaf", [](const fs::path& file) { return test::errorText(readEaf(file)); });
  CHECK(checked >= 8);
}
