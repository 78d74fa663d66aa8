#include "AnnotationSamples.h"
#include "core/annotations/TextGridFormat.h"
#include "tests/support/MalformedCorpus.h"
#include "tests/support/TempDir.h"

#include <catch2/catch.hpp>

using namespace twh;
namespace fs = std::filesystem;

namespace {

/// What a TextGrid can hold of a document: names and labelled intervals, no notes,
/// participants, vocabularies or unlabelled intervals (Praat's gaps).
AnnotationDocument textGridView(const AnnotationDocument& document) {
  AnnotationDocument view;
  for (const Tier& tier : document.tiers()) {
    Tier kept{tier.name, {}, std::nullopt, {}};
    for (const Interval& interval : tier.intervals)
      if (!interval.label.empty())
        kept.intervals.push_back({interval.startMs, interval.endMs, interval.label, ""});
    REQUIRE(view.addTier(std::move(kept)));
  }
  return view;
}

} // namespace

TEST_CASE("json -> TextGrid -> json keeps every labelled interval exactly") {
  const AnnotationDocument document = test::richDocument();
  test::TempDir dir;
  REQUIRE(writeTextGrid(dir / "take.TextGrid", document));
  auto imported = readTextGrid(dir / "take.TextGrid");
  REQUIRE(imported);
  CHECK(imported->skipped.empty());
  CHECK(imported->document == textGridView(document));
  CHECK(annotationsToTextGrid(imported->document) == annotationsToTextGrid(textGridView(document)));
}

TEST_CASE(
    "the long format is what Praat writes: gaps filled, exact decimal times, quotes doubled") {
  AnnotationDocument document;
  REQUIRE(document.addTier(
      Tier{"say \"hi\"", "", std::nullopt, {{1500, 2001, "a \"quoted\" word", ""}}}));
  REQUIRE(document.addTier(Tier{"empty", "", std::nullopt, {}}));
  const std::string text = annotationsToTextGrid(document);
  CHECK(text ==
        "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\nxmin = 0 \nxmax = 2.001 "
        "\ntiers? <exists> \n"
        "size = 2 \nitem []: \n"
        "    item [1]:\n        class = \"IntervalTier\" \n        name = \"say \"\"hi\"\"\" \n"
        "        xmin = 0 \n        xmax = 2.001 \n        intervals: size = 2 \n"
        "        intervals [1]:\n            xmin = 0 \n            xmax = 1.5 \n            text "
        "= \"\" \n"
        "        intervals [2]:\n            xmin = 1.5 \n            xmax = 2.001 \n"
        "            text = \"a \"\"quoted\"\" word\" \n"
        "    item [2]:\n        class = \"IntervalTier\" \n        name = \"empty\" \n"
        "        xmin = 0 \n        xmax = 2.001 \n        intervals: size = 1 \n"
        "        intervals [1]:\n            xmin = 0 \n            xmax = 2.001 \n            "
        "text = \"\" \n");
}

TEST_CASE("the short format, UTF-16 and point tiers read too") {
  const std::string shortFormat =
      "File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n\n0\n2.5\n<exists>\n2\n"
      "\"IntervalTier\"\n\"words\"\n0\n2.5\n3\n0\n0.7\n\"hello\"\n0.7\n1.2\n\"\"\n1.2\n2.5\n"
      "\"world\"\n\"TextTier\"\n\"beats\"\n0\n2.5\n2\n0.5\n\"b1\"\n1.5\n\"b2\"\n";
  auto parsed = parseTextGrid(shortFormat, "short.TextGrid");
  REQUIRE(parsed);
  REQUIRE(parsed->document.tiers().size() == 1);
  CHECK(parsed->document.tier(0).intervals ==
        std::vector<Interval>{{0, 700, "hello", ""}, {1200, 2500, "world", ""}});
  CHECK(parsed->skipped ==
        std::vector<std::string>{"tier 'beats': a point tier (TextTier) with 2 points"});

  std::string utf16 = "\xFF\xFE";
  for (char c :
       std::string("File type = \"ooTextFile\"\nObject class = \"TextGrid\"\n0\n1\n<exists>\n1\n"
                   "\"IntervalTier\"\n\"x\"\n0\n1\n1\n0\n1\n\"\xE9\"\n")) {
    utf16 += c;
    utf16 += '\0';
  }
  auto wide = parseTextGrid(utf16, "wide.TextGrid");
  REQUIRE(wide);
  CHECK(wide->document.tier(0).intervals[0].label == "\xC3\xA9"); // é, as UTF-8
}

TEST_CASE("every malformed TextGrid is refused with its expected message") {
  const int checked = test::checkMalformedCorpus("textgrid", ".TextGrid", [](const fs::path& file) {
    return test::errorText(readTextGrid(file));
  });
  CHECK(checked >= 8);
}
