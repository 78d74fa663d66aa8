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

// The finger chains of both hands, for fingertip positions in the wrist frame: each chain
// of the layout hanging from the wrist and ending in the fingertip, an End Site of its last
// joint or else a tip joint (a child without children, such as Mixamo's *4 joints).

namespace twh {

/// The bone offsets of both hands' chains: joints[i] is the translation of the layout's
/// finger joint i in its parent's frame (the wrist for a chain's first joint), tips[c] the
/// fingertip of chain c in its last joint's frame. In file units (cm).
struct FingerChains {
  std::vector<glm::dvec3> joints;
  std::vector<glm::dvec3> tips;
};

/// The chains of a take at frame 0 (position channels replace OFFSET components, as
/// sampleLocalPose does), `layout` built from its skeleton. Refuses a chain whose first
/// joint is not a child of its wrist or whose joints do not follow each other, and a last
/// joint without a fingertip; `file` names the take.
Result<FingerChains> readFingerChains(const Motion& motion, const SynthesisLayout& layout,
                                      const std::string& file);

/// Fingertip positions in the wrist frame (fingertipCount() a frame, cm) of every frame of
/// a take, through the take's own local pose (rotations and offsets of that frame).
/// Refuses what readFingerChains refuses.
Result<std::vector<glm::dvec3>> fingertipTrack(const Motion& motion, const SynthesisLayout& layout,
                                               const std::string& file);

/// Fingertip positions in the wrist frame for one frame of local finger rotations (the
/// layout's finger joints) on the chains' offsets.
std::vector<glm::dvec3> fingertipPositions(const FingerChains& chains,
                                           const SynthesisLayout& layout,
                                           std::span<const glm::dquat> rotations);

} // namespace twh
