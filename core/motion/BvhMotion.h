#pragma once

#include "core/Error.h"
#include "core/motion/BvhReader.h"

#include <cstddef>
#include <string>

// The MOTION section of a BVH file (internal to core/motion; BvhReader.h is the interface).

namespace twh::bvh {

/// Parses the MOTION section in [p, end) (p just after the MOTION keyword, on `line`) for
/// `skeleton`: Frames:, Frame Time: and the rows, in parallel chunks. Refuses, with file:line,
/// a bad header, a Frames: claim the text is too small to hold (before allocating), rows of the
/// wrong width, non-numbers and non-finite values, and truncated motion.
Result<BvhFile> parseMotion(Skeleton skeleton, const char* p, const char* end, std::size_t line,
                            const std::string& fileName, const BvhReadOptions& options);

} // namespace twh::bvh
