#include "app/cli/BvhInput.h"

#include <iostream>

namespace twh::cli {

std::optional<BvhFile> loadBvhOrReport(const std::string& path) {
  auto file = readBvh(path);
  if (!file) {
    std::cerr << "twh: " << file.error().text() << "\n";
    return std::nullopt;
  }
  for (const std::string& warning : file->warnings)
    std::cerr << "twh: warning: " << warning << "\n";
  return std::move(file.value());
}

std::optional<SkeletonRoles> loadRolesOrReport(const Skeleton& skeleton, const std::string& bvhPath,
                                               const std::string& rolesFile) {
  auto roles = loadJointRoles(skeleton, bvhPath, rolesFile);
  if (!roles) {
    std::cerr << "twh: " << roles.error().text() << "\n";
    return std::nullopt;
  }
  return std::move(roles.value());
}

} // namespace twh::cli
