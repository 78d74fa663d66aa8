#include "core/models/ModelFile.h"
#include "tests/support/MalformedCorpus.h"

#include <catch2/catch.hpp>
#include <filesystem>

using namespace twh;

TEST_CASE("every file of the malformed model corpus is refused with its expected message") {
  const int checked =
      test::checkMalformedCorpus("model", ".twhm", [](const std::filesystem::path& file) {
        return test::errorText(loadModelFile(file));
      });
  CHECK(checked >= 18);
}
