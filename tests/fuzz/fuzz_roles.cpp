// libFuzzer harness for roles files: any bytes over the Mixamo test skeleton must give roles
// or an Error naming a line, never a crash or a hang. Run: scripts/fuzz SECONDS roles.
#include "core/motion/BvhReader.h"
#include "core/motion/JointRoles.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const twh::Motion motion = twh::readBvh(TWH_ROLES_SKELETON).value().motion;
  static const twh::SkeletonRoles inferred = twh::inferJointRoles(motion.skeleton);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto roles = twh::applyRoleOverrides(motion.skeleton, inferred, text, "fuzz.roles.json");
  if (roles.ok() && roles->joints.size() != motion.skeleton.jointCount()) __builtin_trap();
  if (!roles.ok() && roles.error().line == 0) __builtin_trap();
  return 0;
}
