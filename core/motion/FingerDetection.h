#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/motion/JointRoles.h"
#include "core/motion/Motion.h"

namespace twh {

/// The 16 finger joints of each TWH hand, in our fixed order (thumb0..3, index1..3,
/// middle1..3, ring1..3, pinky1..3), found by name: the two hands list their fingers in
/// different orders in the files. An entry is -1 where the skeleton lacks that joint.
struct TwhFingerJoints {
  static constexpr std::size_t kPerHand = 16;
  std::array<int, kPerHand> left{};
  std::array<int, kPerHand> right{};

  /// Names in our order for one side ('l' or 'r'): "b_l_thumb0", ...
  static std::array<std::string, kPerHand> names(char side);
  bool complete() const;
};

TwhFingerJoints findTwhFingerJoints(const Skeleton& skeleton);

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
