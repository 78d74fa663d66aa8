#pragma once

#include "core/motion/JointRoles.h"
#include "core/motion/Skeleton.h"

#include <vector>

namespace twh::render {

/// The shape the body mesh gives a joint's bone, from the joint's role (core/motion/JointRoles):
/// twists take the part of the limb they roll (Wrist before the hand), tip markers the part
/// of the chain they end (a head top is Head, a finger tip its finger). Face joints, other
/// markers and the joints above the pelvis (a world root) get no geometry: Skipped.
enum class BodyPart {
  Skipped,
  Hips,
  Spine,
  Neck,
  Head,
  Shoulder,
  UpperArm,
  Forearm,
  Wrist,
  Hand,
  Thumb,
  Index,
  Middle,
  Ring,
  Pinky,
  Thigh,
  Shin,
  Foot,
  Toe,
  Other,
};

/// The part of every joint of `skeleton`, whose roles are `roles`.
std::vector<BodyPart> bodyParts(const Skeleton& skeleton, const SkeletonRoles& roles);

/// Whether the part is one of the five fingers.
inline bool isFinger(BodyPart part) {
  return part == BodyPart::Thumb || part == BodyPart::Index || part == BodyPart::Middle ||
         part == BodyPart::Ring || part == BodyPart::Pinky;
}

} // namespace twh::render
