#include "core/takes/Transcript.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

using namespace twh;

TEST_CASE("transcript lines give words in file order", "[transcript]") {
  const auto words = parseTranscript("0.5\t0.9\thello\r\n\n1.0\t1.25\tworld of words\n", "t.tsv");
  REQUIRE(words.ok());
  REQUIRE(words->size() == 2);
  CHECK(words->at(0).startSeconds == 0.5);
  CHECK(words->at(0).endSeconds == 0.9);
  CHECK(words->at(0).text == "hello");
  CHECK(words->at(1).text == "world of words");
}

TEST_CASE("malformed transcript lines are refused with their line", "[transcript]") {
  struct Case {
    const char* text;
    std::size_t line;
    const char* message;
  };
  const Case cases[] = {
      {"0\t1\ta\n1\t2\n", 2, "expected start<TAB>end<TAB>word"},
      {"x\t1\ta\n", 1, "expected a start time in seconds"},
      {"0\t1s\ta\n", 1, "expected an end time in seconds"},
      {"-1\t1\ta\n", 1, "expected a start time in seconds"},
      {"0\tnan\ta\n", 1, "expected an end time in seconds"},
      {"\n\n2\t1\ta\n", 3, "end time is before the start time"},
  };
  for (const Case& c : cases) {
    const auto words = parseTranscript(c.text, "bad.tsv");
    REQUIRE_FALSE(words.ok());
    CHECK(words.error().file == "bad.tsv");
    CHECK(words.error().line == c.line);
    CHECK(words.error().message == c.message);
  }
}

TEST_CASE("a transcript file is read; a missing one is refused by name", "[transcript]") {
  const auto dir = std::filesystem::temp_directory_path() / "twh_test_transcript";
  std::filesystem::create_directories(dir);
  const auto path = dir / "take.tsv";
  std::ofstream(path) << "0.1\t0.2\tyes\n";
  const auto words = readTranscript(path);
  REQUIRE(words.ok());
  CHECK(words->front().text == "yes");
  const auto missing = readTranscript(dir / "missing.tsv");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().file == (dir / "missing.tsv").string());
  std::filesystem::remove_all(dir);
}
