#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"

#include <filesystem>
#include <ostream>

namespace twh {

struct BvhWriteOptions {
  /// Digits after the decimal point; -1 writes the shortest text that reads back to the
  /// identical double (exact round trip).
  int decimals = -1;
};

/// Writes the hierarchy and motion as BVH text (tabs for indentation, LF line ends).
void writeBvh(std::ostream& out, const Motion& motion, const BvhWriteOptions& options = {});

/// Writes a BVH file atomically: a temporary file beside `path`, renamed on success, so a
/// failed write never leaves a half-written file.
Result<Done> writeBvhFile(const std::filesystem::path& path, const Motion& motion,
                          const BvhWriteOptions& options = {});

} // namespace twh
