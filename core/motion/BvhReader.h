#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace twh {

struct BvhReadOptions {
  /// Threads for the MOTION section; 0 picks the hardware concurrency.
  unsigned threads = 0;
};

/// A parsed file and what was tolerated while reading it (extra rows past Frames:).
struct BvhFile {
  Motion motion;
  std::vector<std::string> warnings;
};

/// Reads a BVH file: any rotation order, 0 to 6 channels per joint, End Sites, tabs, CRLF,
/// keywords in any case, '.' ':' and spaces in names. Refuses, with "file:line: what was
/// expected", every malformed file: truncated motion, wrong number of values on a row,
/// non-numbers, NaN or infinity, missing MOTION, unbalanced braces, zero frames or frame
/// time, binary data, and a Frames: claim the file is too small to hold (checked before
/// allocating). Rows beyond Frames: are ignored with a warning.
Result<BvhFile> readBvh(const std::filesystem::path& path, const BvhReadOptions& options = {});

/// Only the HIERARCHY section of BVH text (anything after it is ignored): for the demo
/// generator, which starts from the real TWH hierarchy.
Result<Skeleton> parseBvhHierarchy(std::string_view text, const std::string& fileName);

/// Only the skeleton of a BVH file, read from its first kMaxHeaderBytes (the motion is not
/// read): what a folder scan needs to know of a take's joints. Refuses what readBvh
/// refuses in the HIERARCHY section, and a hierarchy longer than that.
inline constexpr std::size_t kMaxHeaderBytes = 1 << 20;
Result<Skeleton> readBvhSkeleton(const std::filesystem::path& path);

/// The same as readBvh on text in memory; `fileName` is used in messages.
Result<BvhFile> parseBvh(std::string_view text, const std::string& fileName,
                         const BvhReadOptions& options = {});

} // namespace twh
