#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"
#include "core/motion/Skeleton.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

// What each joint of a skeleton is in a human body, for every part of the tool that needs
// to know (finger detection, the generated body, cameras, the floor, synthesis). Inferred
// from the topology and the bind pose first: the chain from the pelvis to the head is the
// spine, the two long side branches off it that end in a hand are the arms, the hand's
// child chains the fingers (the thumb the chain that lies apart from the others, the rest
// ordered across the palm), the long downward branches the legs. Names settle what the
// chain leaves open (which of two coincident joints is the twist, where the clavicle ends,
// which side is left) and are used only where they agree with it: `LeftShoulder` is the
// clavicle when `LeftArm` follows it and the upper arm when `LeftCollar` comes before it.

namespace twh {

enum class JointRole : std::uint8_t {
  Other,
  Pelvis,
  Spine,
  Neck,
  Head,
  Face,     ///< jaw, eyes, teeth, tongue: anything hanging off the head
  Clavicle, ///< the shoulder girdle from the spine to the shoulder joint (scapula helpers too)
  UpperArm,
  Forearm,
  Hand,
  Finger,
  UpperLeg,
  LowerLeg,
  Foot,
  Toe,
  Twist,  ///< roll helpers inside a limb
  Helper, ///< zero-length joints and markers (tips, navel, deltoid)
};

enum class BodySide : std::uint8_t { Center, Left, Right };
enum class FingerName : std::uint8_t { None, Thumb, Index, Middle, Ring, Pinky };
/// Where a joint's role came from: the chain (topology and bind pose), the joint's name
/// (where the chain left it open), or a roles file.
enum class RoleSource : std::uint8_t { Chain, Name, File };

std::string_view roleName(JointRole role);
std::string_view sideName(BodySide side);
std::string_view fingerName(FingerName finger);
std::string_view sourceName(RoleSource source);
std::optional<JointRole> parseRole(std::string_view text);
std::optional<BodySide> parseSide(std::string_view text);
std::optional<FingerName> parseFinger(std::string_view text);

struct JointRoleInfo {
  JointRole role = JointRole::Other;
  BodySide side = BodySide::Center;
  FingerName finger = FingerName::None; ///< for role Finger only
  std::uint8_t segment = 0;             ///< 1..4 from the hand outwards, for role Finger only
  RoleSource source = RoleSource::Chain;
};

/// 0 for Left, 1 for Right: the index of per-side arrays.
inline constexpr std::size_t kLeft = 0;
inline constexpr std::size_t kRight = 1;

/// The roles of every joint of one skeleton and where the body stands in its bind pose.
struct SkeletonRoles {
  std::vector<JointRoleInfo> joints; ///< one per skeleton joint
  glm::dvec3 up{0.0, 1.0, 0.0};      ///< a principal axis
  glm::dvec3 forward{0.0, 0.0, 1.0}; ///< horizontal, toward the toes (or the face)
  double unitPerCm =
      1.0; ///< file units per centimetre (an adult of 172 cm; without feet or head, an arm of 53)

  /// Derived from `joints` by index(): the joints of each structure, in topological order.
  int pelvis = -1;
  int head = -1;
  std::vector<int> spineChain;      ///< pelvis, spine, neck and head joints up to the head
  std::array<int, 2> hands{-1, -1}; ///< by kLeft / kRight
  std::array<std::vector<int>, 2>
      armChains; ///< the hand and the limb joints above it, shoulder first
  /// Per hand, its fingers thumb..pinky (those it has), each from segment 1 outwards.
  std::array<std::vector<std::vector<int>>, 2> fingers;
  std::array<std::vector<int>, 2> feet; ///< foot and toe joints of each leg

  /// Rebuilds the derived members from `joints` (after overrides).
  void index(const Skeleton& skeleton);
  /// Finger joints of one hand (0 without fingers).
  std::size_t fingerJointCount(std::size_t side) const;
  /// Every finger joint of both hands, left hand first, each hand thumb..pinky, segments
  /// outwards: the order finger channels are listed in everywhere.
  std::vector<int> fingerJoints() const;
  /// The parts of a whole body this skeleton lacks, in words ("head", "left hand", "right
  /// foot", "left fingers"...): what consumers report when they need one.
  std::vector<std::string> missingParts() const;
};

/// Roles of every joint of `skeleton`, from its chains and bind pose, names settling what
/// those leave open. Never fails: what cannot be read is Other.
SkeletonRoles inferJointRoles(const Skeleton& skeleton);

/// Applies a roles file (the JSON of `twh skeleton --json`; only its "joints" are read,
/// each entry overriding the role of the joint it names) over `roles`. Refuses text that
/// does not parse, an unknown key, role, side or finger, a finger without its finger and
/// segment 1..4, a joint the skeleton lacks or listed twice, and a role given to two joints
/// where one is allowed (pelvis, head; per side hand, upper_arm, forearm, upper_leg,
/// lower_leg, foot; per finger and segment): "file:line: what was expected".
Result<SkeletonRoles> applyRoleOverrides(const Skeleton& skeleton, SkeletonRoles roles,
                                         std::string_view text, const std::string& file);

/// The roles of a take's skeleton: inferred, then `rolesFile` if given, else
/// `<bvhPath>.roles.json` if it exists beside the take. Refuses what applyRoleOverrides
/// refuses and a named file that cannot be read.
Result<SkeletonRoles> loadJointRoles(const Skeleton& skeleton, const std::string& bvhPath,
                                     const std::string& rolesFile = "");

/// The ground height (along roles.up, file units): a low percentile of the lowest foot or
/// toe point (joints and their end sites) over the frames, so one bad frame does not move
/// it; the bind pose's lowest point where it lies at most 2 cm below that (it marks the
/// ground: TWH's body_world). A skeleton without feet, or a motion without frames, stands
/// on its bind pose's lowest point.
double groundHeight(const Motion& motion, const SkeletonRoles& roles);

/// The lowest point of the bind pose (OFFSETs alone) along `up`.
double bindFloor(const Skeleton& skeleton, const glm::dvec3& up);

} // namespace twh
