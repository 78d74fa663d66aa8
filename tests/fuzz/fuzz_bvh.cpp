// libFuzzer harness for the BVH reader and the joint roles of what it reads: any bytes must
// give a Motion or an Error, never a crash, a hang or a huge allocation. Run: scripts/fuzz SECONDS
// (docs/architecture.md, Tests).
#include "core/motion/BvhReader.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (unsigned threads : {1u, 3u}) {
    auto file = twh::parseBvh(text, "fuzz.bvh", {threads});
    if (file.ok()) twh::groundHeight(file->motion, twh::inferJointRoles(file->motion.skeleton));
    if (file.ok() && file->motion.frameCount > 0) {
      twh::worldPose(file->motion, 0);
      twh::worldPose(file->motion, file->motion.frameCount - 1);
    }
  }
  return 0;
}
