#include "core/motion/BvhReader.h"
#include "core/motion/FingerDetection.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

using namespace twh;

namespace {

Motion twoFrameTake(double fingerMotion) {
  std::ifstream in(std::string(TWH_RESOURCE_DIR) + "/twh-skeleton-hierarchy.bvh");
  std::stringstream text;
  text << in.rdbuf() << "MOTION\nFrames: 2\nFrame Time: 0.0111111\n";
  for (int f = 0; f < 2; ++f) {
    for (int c = 0; c < 498; ++c)
      text << (c ? " " : "") << 0;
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

TEST_CASE("a take has fingers only when the finger joints move") {
  CHECK(detectFingers(twoFrameTake(25.0)).hasFingers());
  const FingerStatus still = detectFingers(twoFrameTake(0.0));
  CHECK(still.present());
  CHECK_FALSE(still.hasFingers());
  auto other = readBvh(std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(other.ok());
  CHECK_FALSE(detectFingers(other->motion).present());
}
