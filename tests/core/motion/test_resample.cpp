#include "core/motion/BvhReader.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/Resample.h"
#include "core/motion/Rotation.h"

#include <catch2/catch.hpp>

using namespace twh;

namespace {

Motion twoJointMotion(std::size_t frames, double fps) {
  std::string text = "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition "
                     "Zposition Zrotation Xrotation Yrotation\n"
                     " JOINT c\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  "
                     "End Site\n  {\n   OFFSET 0 5 0\n  }\n }\n}\n"
                     "MOTION\nFrames: " +
                     std::to_string(frames) + "\nFrame Time: " + std::to_string(1.0 / fps) + "\n";
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = double(f);
    text += std::to_string(t) + " 0 " + std::to_string(-t) + " " + std::to_string(10 * t) +
            " 0 0 0 " + std::to_string(20 * t) + " " + std::to_string(-5 * t) + "\n";
  }
  auto file = parseBvh(text, "two.bvh");
  REQUIRE(file.ok());
  return std::move(file->motion);
}

} // namespace

TEST_CASE("resampling to the same rate is the identity") {
  const Motion motion = twoJointMotion(20, 90);
  const Motion same = resampleMotion(motion, 90);
  CHECK(same.frameCount == motion.frameCount);
  CHECK(same.values == motion.values);
}

TEST_CASE("90 -> 10 fps keeps every ninth frame exactly") {
  const Motion motion = twoJointMotion(91, 90);
  const Motion slow = resampleMotion(motion, 10);
  REQUIRE(slow.frameCount == 11);
  CHECK(slow.fps() == Approx(10));
  for (std::size_t k = 0; k < slow.frameCount; ++k)
    for (std::size_t c = 0; c < 9; ++c)
      CHECK(slow.frame(k)[c] == motion.frame(9 * k)[c]);
}

TEST_CASE("halfway between two frames rotations are slerped and positions lerped") {
  const Motion motion = twoJointMotion(2, 10);
  const Motion fast = resampleMotion(motion, 20);
  REQUIRE(fast.frameCount == 3);
  const auto mid = fast.frame(1);
  CHECK(mid[0] == Approx(0.5));
  CHECK(mid[2] == Approx(-0.5));
  // Root: a single-axis rotation 0 -> 10 deg about Z: halfway is exactly 5 deg.
  CHECK(mid[3] == Approx(5.0));
  // Child: slerp of identity and Rx(20)Ry(-5) is that rotation's half-angle about its axis.
  const std::array<std::uint8_t, 3> zxy{2, 0, 1};
  const std::array<double, 3> endAngles{0, 20, -5};
  const glm::dquat end = eulerToQuat(endAngles, zxy);
  const glm::dquat half = glm::slerp(glm::dquat(1, 0, 0, 0), end, 0.5);
  const std::array<double, 3> got{mid[6], mid[7], mid[8]};
  const glm::dquat q = eulerToQuat(got, zxy);
  CHECK(std::abs(glm::dot(q, half)) == Approx(1.0).margin(1e-12));
  CHECK(fast.frame(2)[7] == Approx(20.0));
}

TEST_CASE("10 -> 90 -> 10 comes back to the same frames") {
  const Motion motion = twoJointMotion(11, 10);
  const Motion up = resampleMotion(motion, 90);
  CHECK(up.frameCount == 91);
  const Motion down = resampleMotion(up, 10);
  REQUIRE(down.frameCount == motion.frameCount);
  for (std::size_t i = 0; i < motion.values.size(); ++i)
    CHECK(down.values[i] == Approx(motion.values[i]).margin(1e-9));
}

TEST_CASE("Euler angles stay continuous across the +-180 degree seam") {
  Motion motion = twoJointMotion(2, 10);
  motion.frame(0)[3] = 170.0;
  motion.frame(1)[3] = 190.0;
  const Motion fast = resampleMotion(motion, 20);
  CHECK(fast.frame(1)[3] == Approx(180.0));
}

TEST_CASE("sampleMotionAt matches resampleMotion at its frame times and clamps outside the take") {
  const Motion motion = twoJointMotion(10, 90);
  const Motion fast = resampleMotion(motion, 360);
  std::vector<double> values(motion.skeleton.channelCount);
  for (std::size_t k : {0, 1, 2, 5, 13, 30}) {
    sampleMotionAt(motion, double(k) / 360.0, values);
    const auto expected = fast.frame(k);
    for (std::size_t c = 0; c < values.size(); ++c)
      CHECK(values[c] == Approx(expected[c]).margin(1e-9));
  }
  sampleMotionAt(motion, -1.0, values);
  CHECK(std::vector<double>(values) ==
        std::vector<double>(motion.frame(0).begin(), motion.frame(0).end()));
  sampleMotionAt(motion, 5.0, values);
  CHECK(std::vector<double>(values) ==
        std::vector<double>(motion.frame(9).begin(), motion.frame(9).end()));
}
