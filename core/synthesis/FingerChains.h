#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"
#include "core/synthesis/SynthesisLayout.h"

#include <array>
#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string>
#include <vector>

// The finger chains of a hand, for fingertip positions in the wrist frame: thumb0..thumb3,
// index1..3, middle1..3, ring1..3, pinky1..3 (TwhFingerJoints order), each chain hanging
// from the wrist and ending in an End Site, the fingertip.

namespace twh {

/// First and last joint of each of a hand's five chains, as indices into its 16 joints.
inline constexpr std::array<int, 5> kChainFirst = {0, 4, 7, 10, 13};
inline constexpr std::array<int, 5> kChainLast = {3, 6, 9, 12, 15};
/// Fingertips: left thumb, index, middle, ring, pinky, then the right ones.
inline constexpr std::size_t kFingertipCount = 2 * kChainFirst.size();

/// The bone offsets of both hands' chains: joints[i] is the translation of finger joint i
/// (SkeletonJoints::fingers order) in its parent's frame (the wrist for a chain's first
/// joint), tips[c] the End Site of chain c in its last joint's frame. In file units (cm).
struct FingerChains {
  std::array<glm::dvec3, kFingerJointCount> joints{};
  std::array<glm::dvec3, kFingertipCount> tips{};
};

/// The chains of a take at frame 0 (position channels replace OFFSET components, as
/// sampleLocalPose does). Refuses a skeleton without the layout's joints, a chain whose
/// first joint is not a child of its wrist or whose joints do not follow each other, and a
/// last joint without an End Site; `file` names the take.
Result<FingerChains> readFingerChains(const Motion& motion, const std::string& file);

/// Fingertip positions in the wrist frame (kFingertipCount a frame, cm) of every frame of
/// a take, through the take's own local pose (rotations and offsets of that frame).
/// Refuses what readFingerChains refuses.
Result<std::vector<glm::dvec3>> fingertipTrack(const Motion& motion, const std::string& file);

/// Fingertip positions in the wrist frame for one frame of 32 local finger rotations
/// (SkeletonJoints::fingers order) on the chains' offsets.
std::array<glm::dvec3, kFingertipCount> fingertipPositions(const FingerChains& chains,
                                                           std::span<const glm::dquat> rotations);

} // namespace twh
