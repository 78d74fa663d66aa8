#pragma once

#include "core/motion/Motion.h"
#include "core/motion/Transform.h"

#include <cstddef>
#include <span>
#include <vector>

namespace twh {

/// The local rotation of one joint at one frame: its rotation channels composed in file order.
glm::dquat jointRotation(const Motion& motion, std::size_t frame, int joint);

/// Local transform of every joint at one frame: position channels replace the matching
/// OFFSET component (the TWH convention; an OFFSET component without a channel is kept),
/// rotation channels compose in file order. `locals` must hold jointCount() entries.
void sampleLocalPose(const Motion& motion, std::size_t frame, std::span<Transform> locals);

/// Job in the style of ozz-animation: world[j] = world[parent[j]] * local[j] over a flat
/// parent array in topological order. Spans are the caller's; nothing is allocated.
struct ForwardKinematics {
  std::span<const std::int32_t> parents;
  std::span<const Transform> locals;
  std::span<Transform> worlds;
  /// Root transform applied above every root joint (identity by default).
  Transform root{};

  /// False when the spans disagree in size (nothing is written then).
  bool run() const;
};

/// World transforms of all joints at one frame (allocates; for tools and tests).
std::vector<Transform> worldPose(const Motion& motion, std::size_t frame);

/// World transforms for frames [first, first + count), frame-major, jointCount() per
/// frame, written into `out` (count * jointCount() entries).
void worldPoses(const Motion& motion, std::size_t first, std::size_t count,
                std::span<Transform> out);

/// World position of each end site for a pose computed by worldPose.
std::vector<glm::dvec3> endSitePositions(const Skeleton& skeleton,
                                         std::span<const Transform> worlds);

} // namespace twh
