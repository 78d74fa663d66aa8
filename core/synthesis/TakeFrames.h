#pragma once

#include "core/Error.h"
#include "core/features/FeatureTrack.h"
#include "core/motion/Motion.h"
#include "core/synthesis/SynthesisLayout.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <vector>

namespace twh {

/// A take at the model rate (10 fps): the 184 raw (not normalised) inputs of every frame and
/// the captured local rotations of the 32 finger joints, from which the outputs are encoded
/// once the distal axes are known (FingerEncoding.h). Row-major, frame by frame.
struct TakeFrames {
  std::size_t frames = 0;
  bool hasFingers = false;        ///< the take carries finger capture (detectFingers)
  std::vector<float> inputs;      ///< frames * kInputDim
  std::vector<float> fingerQuats; ///< frames * kFingerJointCount * 4 (w, x, y, z), sign-continuous
};

/// The pipeline from a take at its own rate to model frames: resampleMotion to 10 fps, local
/// rotations and head-to-wrist transforms, velocities, and `audio10` (a track already
/// resampled to 10 fps with resampleTrack; null when the take has no audio). Refuses a
/// skeleton that lacks a joint of the layout (`file` names it in the error).
Result<TakeFrames> extractTakeFrames(const Motion& motion, const FeatureTrack* audio10,
                                     const std::string& file);

/// Reads the BVH and the WAV (when given), extracts the features and runs the pipeline.
Result<TakeFrames> loadTakeFrames(const std::filesystem::path& bvh,
                                  const std::optional<std::filesystem::path>& wav);

} // namespace twh
