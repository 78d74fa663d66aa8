#pragma once

#include <optional>
#include <string>

#include "core/motion/BvhReader.h"

namespace twh::cli {

/// Reads a BVH for a command: prints the warnings and, on failure, the error to stderr.
std::optional<BvhFile> loadBvhOrReport(const std::string& path);

} // namespace twh::cli
