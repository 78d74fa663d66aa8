#include "app/cli/BvhInput.h"

#include <iostream>

namespace twh::cli {

std::optional<BvhFile> loadBvhOrReport(const std::string& path) {
  auto file = readBvh(path);
  if (!file) {
    std::cerr << "twh: " << file.error().text() << "\n";
    return std::nullopt;
  }
  for (const std::string& warning : file->warnings) std::cerr << "twh: warning: " << warning << "\n";
  return std::move(file.value());
}

} // namespace twh::cli
