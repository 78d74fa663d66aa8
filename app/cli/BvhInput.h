#pragma once

#include "core/motion/BvhReader.h"
#include "core/motion/JointRoles.h"

#include <optional>
#include <string>

namespace twh::cli {

/// Reads a BVH for a command: prints the warnings and, on failure, the error to stderr.
std::optional<BvhFile> loadBvhOrReport(const std::string& path);

/// The roles of a take's skeleton (inferred, then `rolesFile` or `<bvh>.roles.json`); prints
/// the error to stderr when a roles file is refused.
std::optional<SkeletonRoles> loadRolesOrReport(const Skeleton& skeleton, const std::string& bvhPath,
                                               const std::string& rolesFile);

} // namespace twh::cli
