#include "core/models/ModelFile.h"
#include "tests/core/models/MalformedModels.h"

using namespace twh;

TEST_CASE("every file of the malformed model corpus is refused with its expected message") {
  const int checked = test::forEachMalformedModel(
      [](const std::filesystem::path& file, const std::string& expected) {
        auto loaded = loadModelFile(file);
        REQUIRE_FALSE(loaded.ok());
        CHECK(loaded.error().text() == expected);
      });
  CHECK(checked >= 18);
}
