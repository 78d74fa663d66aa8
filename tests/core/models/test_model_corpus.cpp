#include "core/models/ModelFile.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

using namespace twh;
namespace fs = std::filesystem;

TEST_CASE("every file of the malformed model corpus is refused with its expected message") {
  const fs::path dir = fs::path(TWH_TEST_DATA) / "malformed" / "model";
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".twhm") continue;
    INFO(entry.path().filename().string());
    std::ifstream in(fs::path(entry.path()).replace_extension(".expected"));
    std::string expected;
    REQUIRE(std::getline(in, expected));
    auto loaded = loadModelFile(entry.path());
    REQUIRE_FALSE(loaded.ok());
    CHECK(loaded.error().text() == entry.path().string() + expected);
    ++checked;
  }
  CHECK(checked >= 6);
}
