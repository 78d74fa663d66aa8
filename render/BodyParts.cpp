#include "render/BodyParts.h"

namespace twh::render {

std::vector<BodyPart> bodyParts(const Skeleton& skeleton, const SkeletonRoles& roles) {
  std::vector<BodyPart> parts(skeleton.jointCount(), BodyPart::Other);
  auto parentPart = [&](std::size_t j) {
    const int parent = skeleton.parents[j];
    return parent >= 0 ? parts[std::size_t(parent)] : BodyPart::Skipped;
  };
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const JointRoleInfo& info = roles.joints[j];
    BodyPart& part = parts[j];
    switch (info.role) {
    case JointRole::Other:
      part = BodyPart::Other;
      break;
    case JointRole::Pelvis:
      part = BodyPart::Hips;
      break;
    case JointRole::Spine:
      part = BodyPart::Spine;
      break;
    case JointRole::Neck:
      part = BodyPart::Neck;
      break;
    case JointRole::Head:
      part = BodyPart::Head;
      break;
    case JointRole::Face:
      part = BodyPart::Skipped;
      break;
    case JointRole::Clavicle:
      part = BodyPart::Shoulder;
      break;
    case JointRole::UpperArm:
      part = BodyPart::UpperArm;
      break;
    case JointRole::Forearm:
      part = BodyPart::Forearm;
      break;
    case JointRole::Hand:
      part = BodyPart::Hand;
      break;
    case JointRole::Finger:
      part = BodyPart(int(BodyPart::Thumb) + int(info.finger) - int(FingerName::Thumb));
      break;
    case JointRole::UpperLeg:
      part = BodyPart::Thigh;
      break;
    case JointRole::LowerLeg:
      part = BodyPart::Shin;
      break;
    case JointRole::Foot:
      part = BodyPart::Foot;
      break;
    case JointRole::Toe:
      part = BodyPart::Toe;
      break;
    case JointRole::Twist: {
      bool beforeHand = false;
      for (int c : skeleton.children(int(j)))
        beforeHand = beforeHand || roles.joints[std::size_t(c)].role == JointRole::Hand;
      part = beforeHand                           ? BodyPart::Wrist
             : parentPart(j) == BodyPart::Skipped ? BodyPart::Other
                                                  : parentPart(j);
      break;
    }
    case JointRole::Helper: {
      const BodyPart end = parentPart(j);
      part = end == BodyPart::Head || end == BodyPart::Toe || end == BodyPart::Foot || isFinger(end)
                 ? end
                 : BodyPart::Skipped;
      break;
    }
    }
  }
  // A world root and anything else above the pelvis carries no flesh.
  if (roles.pelvis >= 0)
    for (int j = skeleton.parents[std::size_t(roles.pelvis)]; j >= 0;
         j = skeleton.parents[std::size_t(j)])
      parts[std::size_t(j)] = BodyPart::Skipped;
  return parts;
}

} // namespace twh::render
