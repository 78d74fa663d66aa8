#include "core/motion/BvhReader.h"
#include "core/motion/ForwardKinematics.h"

#include <catch2/catch.hpp>

using namespace twh;

namespace {

// root: 6 channels; arm: 6 channels whose position replaces OFFSET; hand: 3 channels.
const char* kChain = R"(HIERARCHY
ROOT root
{
  OFFSET 100 100 100
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT arm
  {
    OFFSET 10 0 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    JOINT hand
    {
      OFFSET 0 5 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      End Site
      {
        OFFSET 0 0 2
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0111111
1 2 3 90 0 0 10 0 0 0 90 0 0 0 0
1 2 3 90 0 0 20 0 0 0 90 0 0 0 90
)";

void checkNear(const glm::dvec3& a, const glm::dvec3& b) {
  CHECK(a.x == Approx(b.x).margin(1e-9));
  CHECK(a.y == Approx(b.y).margin(1e-9));
  CHECK(a.z == Approx(b.z).margin(1e-9));
}

} // namespace

TEST_CASE("forward kinematics matches hand-computed positions on a 6-channel chain") {
  auto file = parseBvh(kChain, "chain.bvh");
  REQUIRE(file.ok());
  const Motion& motion = file->motion;
  // Frame 0: root at (1,2,3) (position channels replace the OFFSET 100 100 100), turned
  // 90 deg about Z. arm: local translation (10,0,0) -> world (1,2,3) + Rz90 (10,0,0) = (1,12,3).
  // hand: arm turns 90 about X; (0,5,0) -> Rx90 -> (0,0,5) -> Rz90 -> (0,0,5): (1,12,8).
  // End site (0,0,2) under the hand (no rotation): Rz90 Rx90 (0,0,2) = Rz90 (0,-2,0) = (2,0,0).
  auto worlds = worldPose(motion, 0);
  checkNear(worlds[0].translation, {1, 2, 3});
  checkNear(worlds[1].translation, {1, 12, 3});
  checkNear(worlds[2].translation, {1, 12, 8});
  auto tips = endSitePositions(motion.skeleton, worlds);
  REQUIRE(tips.size() == 1);
  checkNear(tips[0], {3, 12, 8});
  // Frame 1: the arm's position channel says 20, so the arm sits at (1,22,3) and the hand at
  // (1,22,8); the hand turns 90 about Y, which maps (0,0,2) to (2,0,0) before the arm's
  // rotations: Rx90 (2,0,0) = (2,0,0); Rz90 (2,0,0) = (0,2,0).
  worlds = worldPose(motion, 1);
  checkNear(worlds[1].translation, {1, 22, 3});
  checkNear(worlds[2].translation, {1, 22, 8});
  checkNear(endSitePositions(motion.skeleton, worlds)[0], {1, 24, 8});
}

TEST_CASE("the FK job refuses spans of the wrong size and applies a root transform") {
  auto file = parseBvh(kChain, "chain.bvh");
  REQUIRE(file.ok());
  const Motion& motion = file->motion;
  std::vector<Transform> locals(3), worlds(2);
  sampleLocalPose(motion, 0, locals);
  CHECK_FALSE((ForwardKinematics{motion.skeleton.parents, locals, worlds}.run()));
  worlds.resize(3);
  Transform lift;
  lift.translation = {0, 0, 1000};
  REQUIRE((ForwardKinematics{motion.skeleton.parents, locals, worlds, lift}.run()));
  checkNear(worlds[2].translation, {1, 12, 1008});
}

TEST_CASE("worldPoses over a range equals worldPose frame by frame") {
  auto file = parseBvh(kChain, "chain.bvh");
  REQUIRE(file.ok());
  std::vector<Transform> range(2 * 3);
  worldPoses(file->motion, 0, 2, range);
  const auto second = worldPose(file->motion, 1);
  for (int j = 0; j < 3; ++j)
    checkNear(range[3 + j].translation, second[j].translation);
}
