#pragma once

#include <string_view>

namespace twh::render {

/// What a joint is in a human body, recognised from its name (TWH, Mixamo, CMU and
/// most mocap naming schemes): it decides the shape the body mesh gives the joint's bone.
/// Face joints (eyes, jaw, teeth, tongue), helpers (navel, deltoid markers) and the world
/// root get no geometry of their own: Skipped.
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

/// Classifies a joint name, case-insensitively; unknown names are Other.
BodyPart classifyJoint(std::string_view name);

/// Whether the part is one of the five fingers.
inline bool isFinger(BodyPart part) {
  return part == BodyPart::Thumb || part == BodyPart::Index || part == BodyPart::Middle ||
         part == BodyPart::Ring || part == BodyPart::Pinky;
}

} // namespace twh::render
