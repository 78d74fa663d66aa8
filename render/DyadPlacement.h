#pragma once

#include "core/motion/Transform.h"
#include "render/CharacterMesh.h"

#include <span>

namespace twh::render {

/// How far apart (cm, hips to hips, on the floor) the two participants of a dyadic take
/// stand when placePair moves the second one, and the distance under which it does.
inline constexpr double kDyadSpacingCm = 150.0;
inline constexpr double kDyadOverlapCm = 50.0;

/// Where to put the two participants of a dyadic take. Each TWH file is captured in its own
/// origin, so both people stand on the same spot; when their hips are within
/// kDyadOverlapCm of each other on the floor (in the first mesh's units), the first stays
/// where it is and the second is turned about the vertical axis through its hips and moved
/// so that it stands kDyadSpacingCm in front of the first, facing it. Participants already
/// placed apart by the data get identity transforms. Compute it once (from the first frame)
/// and apply the same transforms to every frame, so that the pair does not drift.
struct DyadPlacement {
  Transform first;
  Transform second;
  bool moved = false;
};

/// The placement from a pose of each participant (world transforms, one per joint of its
/// mesh). Poses that do not match their mesh's joint count give identity transforms.
DyadPlacement placePair(const CharacterMesh& firstMesh, std::span<const Transform> firstPose,
                        const CharacterMesh& secondMesh, std::span<const Transform> secondPose);

/// Moves every joint of a world pose by the placement transform (placement * joint).
void applyPlacement(const Transform& placement, std::span<Transform> pose);

} // namespace twh::render
