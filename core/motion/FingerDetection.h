#pragma once

#include "core/motion/JointRoles.h"
#include "core/motion/Motion.h"

#include <cstddef>

namespace twh {

/// Whether a take carries finger capture: its skeleton has finger joints (by their roles,
/// whatever the naming) and at least one of their rotation channels moves more than
/// kMovingDegrees over the take (noFingers files keep the fingers in one fixed pose).
struct FingerStatus {
  static constexpr double kMovingDegrees = 1.0;
  std::size_t jointCount = 0; ///< finger joints of both hands
  double rangeDegrees = 0;    ///< largest max-min of any finger rotation channel
  bool present() const { return jointCount > 0; }
  bool hasFingers() const { return present() && rangeDegrees > kMovingDegrees; }
};

FingerStatus detectFingers(const Motion& motion, const SkeletonRoles& roles);
/// The same with the roles inferred from the skeleton.
FingerStatus detectFingers(const Motion& motion);

} // namespace twh
