#pragma once

#include "core/motion/FingerDetection.h"
#include "core/takes/TakeScanner.h"

#include <filesystem>
#include <optional>
#include <string>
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

/// What the studio says of a participant's fingers: a word for the take browser's column
/// and a sentence for its tooltip and the Inspector. `named` is what the file name or
/// metadata.csv says; `motion`, once the take is opened, what its finger channels do.
/// "yes" / "no" when the two agree or only the name is known, "?" when neither is known;
/// from the motion alone (or against the name) "moving", "fixed" or "none": moving fingers
/// are called captured only when the name or metadata says so (a synthesized file moves them
/// too).
struct FingerVerdict {
  std::string word;
  std::string sentence;
};
FingerVerdict fingerVerdict(FingerCapture named, const std::optional<FingerStatus>& motion);

} // namespace twh::studio
