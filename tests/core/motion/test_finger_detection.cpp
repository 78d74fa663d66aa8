#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/motion/BvhReader.h"
#include "core/motion/FingerDetection.h"

using namespace twh;

namespace {

Motion twoFrameTake(double fingerMotion) {
  std::ifstream in(std::string(TWH_RESOURCE_DIR) + "/twh-skeleton-hierarchy.bvh");
  std::stringstream text;
  text << in.rdbuf() << "MOTION\nFrames: 2\nFrame Time: 0.0111111\n";
  for (int f = 0; f < 2; ++f) {
    for (int c = 0; c < 498; ++c) text << (c ? " " : "") << 0;
    text << "\n";
  }
  auto file = parseBvh(text.str(), "take.bvh");
  REQUIRE(file.ok());
  Motion motion = std::move(file->motion);
  const int knuckle = motion.skeleton.find("b_r_middle1");
  motion.frame(1)[motion.skeleton.channels[knuckle].first + 3] = fingerMotion;
  return motion;
}

} // namespace

TEST_CASE("TWH finger joints are found by name though the hands list them differently") {
  const Motion motion = twoFrameTake(0);
  const TwhFingerJoints joints = findTwhFingerJoints(motion.skeleton);
  REQUIRE(joints.complete());
  CHECK(motion.skeleton.names[joints.right[0]] == "b_r_thumb0");
  CHECK(motion.skeleton.names[joints.left[4]] == "b_l_index1");
  // In the file the right hand lists index first and the left hand thumb first.
  CHECK(joints.right[4] < joints.right[0]);
  CHECK(joints.left[0] < joints.left[4]);
}

TEST_CASE("a take has fingers only when the finger joints move") {
  CHECK(detectFingers(twoFrameTake(25.0)).hasFingers());
  const FingerStatus still = detectFingers(twoFrameTake(0.0));
  CHECK(still.present());
  CHECK_FALSE(still.hasFingers());
  auto other = readBvh(std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(other.ok());
  CHECK_FALSE(detectFingers(other->motion).present());
}
