#include "tests/support/TempDir.h"

#include <atomic>
#include <random>
#include <unistd.h>

namespace twh::test {

TempDir::TempDir(const std::string& name) {
  static std::atomic<int> counter{0};
  static const unsigned salt = std::random_device{}();
  path_ = std::filesystem::temp_directory_path() /
          ("twh-test-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(salt) +
           "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

} // namespace twh::test
