#include "tests/support/MalformedCorpus.h"

#include "tests/support/TextFiles.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

namespace twh::test {

int checkMalformedCorpus(const std::string& folder, const std::string& extension,
                         const std::function<std::string(const std::filesystem::path&)>& read) {
  const auto dir = std::filesystem::path(TWH_TEST_DATA) / "malformed" / folder;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  int checked = 0;
  for (const auto& file : files) {
    const auto expectedPath = std::filesystem::path(file).replace_extension(".expected");
    if (extension.empty()) {
      if (file.extension() == ".expected" || !std::filesystem::exists(expectedPath)) continue;
    } else {
      if (file.extension() != extension) continue;
    }
    INFO(file.filename().string());
    REQUIRE(std::filesystem::exists(expectedPath));
    std::string expected = readText(expectedPath);
    while (!expected.empty() && expected.back() == '\n')
      expected.pop_back();
    CHECK(read(file) == file.string() + expected);
    ++checked;
  }
  return checked;
}

} // namespace twh::test
