#pragma once

#include "core/takes/TakeScanner.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace twh::studio {

/// The length of a BVH file's motion from its header alone (Frames: times Frame Time:, at
/// the whole frame rate Motion::fps() would use), reading at most the first 4 MB; empty
/// when the file cannot be read or the header lacks either line.
std::optional<double> bvhHeaderDuration(const std::filesystem::path& bvh);

/// A folder scan with the length of each take's first participant, for the take browser.
struct FolderSummary {
  std::filesystem::path folder;
  TakeScan scan;
  std::vector<std::optional<double>> durations; ///< one per scan.takes entry
};

} // namespace twh::studio
