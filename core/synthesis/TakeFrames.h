#pragma once

#include "core/Error.h"
#include "core/features/FeatureTrack.h"
#include "core/motion/Motion.h"
#include "core/motion/Transform.h"
#include "core/synthesis/SynthesisLayout.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace twh {

/// A take at the model rate (10 fps): the raw (not normalised) inputs of every frame and
/// the captured local rotations of the layout's finger joints, from which the outputs are
/// encoded once the distal axes are known (FingerEncoding.h). Row-major, frame by frame.
struct TakeFrames {
  std::size_t frames = 0;
  bool hasFingers = false;             ///< the take carries finger capture (detectFingers)
  std::size_t inputDim = 0;            ///< of the layout the frames were extracted with
  std::size_t fingerJoints = 0;        ///< of that layout
  std::uint64_t layoutFingerprint = 0; ///< SynthesisLayout::fingerprint() of that layout
  std::vector<float> inputs;           ///< frames * inputDim
  std::vector<float> fingerQuats;      ///< frames * fingerJoints * 4 (w, x, y, z), sign-continuous
};

/// Fills `locals` (one per joint of the posed skeleton) with model frame `frame`'s pose.
using PoseAtFrame = std::function<void(std::size_t frame, std::span<Transform> locals)>;

/// The frames of `frames` model-rate poses of a skeleton (`parents`) laid out by `layout`:
/// local rotations and head-to-wrist transforms, velocities, and `audio10` (a track
/// already resampled to 10 fps with resampleTrack; null when the take has no audio).
/// hasFingers is left false.
TakeFrames framesFromPoses(const SynthesisLayout& layout, std::span<const std::int32_t> parents,
                           std::size_t frames, const PoseAtFrame& pose,
                           const FeatureTrack* audio10);

/// The pipeline from a take at its own rate to model frames: resampleMotion to 10 fps,
/// then framesFromPoses on the take's own skeleton (`layout` built from it).
TakeFrames extractTakeFrames(const Motion& motion, const SynthesisLayout& layout,
                             const FeatureTrack* audio10);

/// Reads the BVH, its roles (loadSynthesisLayout) and the WAV (when given), extracts the
/// features and runs the pipeline. Refuses a skeleton without a layout.
Result<TakeFrames> loadTakeFrames(const std::filesystem::path& bvh,
                                  const std::optional<std::filesystem::path>& wav);

} // namespace twh
