// libFuzzer harness for take-folder scanning: the input describes a small tree, one line a
// path below the root ("a/b/take1_deep5.bvh"; a trailing '/' makes a folder, "@link -> target"
// a symbolic link, which may point at a parent), and after the first empty line the text of
// every metadata.csv. The tree is built in a fresh temporary folder and scanned with the
// default and with tight limits: never a crash, a hang or an endless walk.
// Run: scripts/fuzz SECONDS scan (docs/architecture.md, Tests).
#include "core/takes/TakeScanner.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxLines = 64;
constexpr std::size_t kMaxComponent = 100;

// The path of a line below root, without empty, "." and ".." components; empty if none.
fs::path relativePath(std::string_view line) {
  fs::path out;
  while (!line.empty()) {
    const std::size_t slash = line.find('/');
    std::string part(line.substr(0, slash));
    line = slash == std::string_view::npos ? std::string_view() : line.substr(slash + 1);
    if (part.empty() || part == "." || part == "..") continue;
    for (char& c : part)
      if (c == '\0') c = '_';
    out /= part.substr(0, kMaxComponent);
  }
  return out;
}

void buildTree(const fs::path& root, std::string_view input) {
  const std::size_t split = input.find("\n\n");
  const std::string_view lines = input.substr(0, split);
  const std::string_view metadata =
      split == std::string_view::npos ? std::string_view() : input.substr(split + 2);
  std::error_code ec;
  std::size_t count = 0;
  for (std::size_t start = 0; start <= lines.size() && count < kMaxLines; ++count) {
    std::size_t end = lines.find('\n', start);
    if (end == std::string_view::npos) end = lines.size();
    std::string_view line = lines.substr(start, end - start);
    start = end + 1;
    if (!line.empty() && line.front() == '@') {
      const std::size_t arrow = line.find(" -> ");
      if (arrow == std::string_view::npos) continue;
      const fs::path link = relativePath(line.substr(1, arrow - 1));
      if (link.empty()) continue;
      fs::create_directories(root / link.parent_path(), ec);
      fs::create_symlink(std::string(line.substr(arrow + 4)), root / link, ec);
      continue;
    }
    const fs::path path = relativePath(line);
    if (path.empty()) continue;
    if (line.back() == '/') {
      fs::create_directories(root / path, ec);
      continue;
    }
    fs::create_directories(root / path.parent_path(), ec);
    std::ofstream(root / path, std::ios::binary) << metadata;
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path root =
      (fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path()) /
      ("twh-fuzz-scan-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directories(root);
  buildTree(root, std::string_view(reinterpret_cast<const char*>(data), size));
  twh::scanTakes(root);
  twh::scanTakes(root, {3, 20});
  fs::remove_all(root, ec);
  return 0;
}
