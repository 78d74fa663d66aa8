#pragma once

#include "core/Error.h"
#include "core/motion/Skeleton.h"

#include <cstddef>
#include <string>
#include <string_view>

// The HIERARCHY section of a BVH file (internal to core/motion; BvhReader.h is the interface).

namespace twh::bvh {

/// A parsed hierarchy and where the text goes on after it.
struct ParsedHierarchy {
  Skeleton skeleton;
  const char* rest = nullptr; ///< just after the MOTION keyword (or the end of the text)
  std::size_t line = 1;       ///< the line `rest` is on
};

/// Parses HIERARCHY up to and including MOTION. With requireMotion false, text that ends after
/// the joints is accepted. Refuses, with file:line, malformed joints, unbalanced braces, absurd
/// sizes (joints, depth, name length) and skeletons that do not validate.
Result<ParsedHierarchy> parseHierarchy(std::string_view text, const std::string& fileName,
                                       bool requireMotion);

} // namespace twh::bvh
