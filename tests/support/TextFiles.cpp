#include "tests/support/TextFiles.h"

#include <fstream>
#include <iterator>

namespace twh::test {

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

} // namespace twh::test
