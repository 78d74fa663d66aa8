#include "core/motion/ForwardKinematics.h"
#include "core/synthesis/TakeFrames.h"
#include "core/takes/DemoTakeGenerator.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

using namespace twh;

TEST_CASE("the layout has the documented sizes and names") {
  CHECK(kInputDim == 184);
  CHECK(kOutputDim == 136);
  CHECK(inputNames().size() == kInputDim);
  CHECK(outputNames().size() == kOutputDim);
  CHECK(inputNames()[0] == "b_root.w");
  CHECK(inputNames()[84] == "d.b_root.w");
  CHECK(inputNames()[168] == "head>l_wrist.tx");
  CHECK(inputNames()[183] == "alpha_ratio");
  CHECK(outputNames()[0] == "b_l_thumb0.w");
  CHECK(outputNames()[24] == "b_l_thumb2.angle");
  CHECK(outputNames()[34] == "b_r_thumb0.w");
  CHECK(outputNames()[68] == "d.b_l_thumb0.w");
}

TEST_CASE("model frames of a demo take follow the layout") {
  DemoTakeOptions options;
  options.seconds = 6;
  const Motion motion = generateDemoMotion(options);
  auto frames = extractTakeFrames(motion, nullptr, "demo.bvh");
  REQUIRE(frames.ok());
  REQUIRE(frames->frames == 60);
  CHECK(frames->hasFingers);
  auto joints = findSkeletonJoints(motion.skeleton, "demo.bvh");
  REQUIRE(joints.ok());
  for (std::size_t f = 1; f < frames->frames; ++f) {
    const float* row = frames->inputs.data() + f * kInputDim;
    const float* prev = row - kInputDim;
    for (std::size_t j = 0; j < kUpperBodyCount; ++j) {
      const glm::dquat q(row[4 * j], row[4 * j + 1], row[4 * j + 2], row[4 * j + 3]);
      const glm::dquat p(prev[4 * j], prev[4 * j + 1], prev[4 * j + 2], prev[4 * j + 3]);
      CHECK(glm::length(q) == Approx(1).margin(1e-5));
      CHECK(glm::dot(q, p) >= 0); // sign-continuous
      for (std::size_t c = 0; c < 4; ++c)
        CHECK(row[84 + 4 * j + c] == Approx(row[4 * j + c] - prev[4 * j + c]).margin(1e-6));
    }
    CHECK(row[kInputDim - 2] == 0.0f); // no audio given
  }
  // Local rotation and head-to-wrist transforms match forward kinematics at 90 fps.
  const std::size_t f = 37;
  const std::vector<Transform> world = worldPose(motion, 9 * f);
  std::vector<Transform> locals(motion.skeleton.jointCount());
  sampleLocalPose(motion, 9 * f, locals);
  const float* row = frames->inputs.data() + f * kInputDim;
  const glm::dquat spine = locals[std::size_t(joints->upperBody[2])].rotation;
  CHECK(std::abs(glm::dot(spine, glm::dquat(row[8], row[9], row[10], row[11]))) ==
        Approx(1).margin(1e-6));
  const Transform rel =
      world[std::size_t(joints->head)].inverse() * world[std::size_t(joints->rightWrist)];
  CHECK(row[175] == Approx(rel.translation.x).margin(1e-3));
  CHECK(row[176] == Approx(rel.translation.y).margin(1e-3));
  CHECK(row[177] == Approx(rel.translation.z).margin(1e-3));
  CHECK(glm::length(rel.translation) > 10.0);
}

TEST_CASE("audio features land in the last two inputs") {
  DemoTakeOptions options;
  options.seconds = 3;
  const Motion motion = generateDemoMotion(options);
  FeatureTrack audio;
  audio.period = {1, 10};
  for (int i = 0; i < 20; ++i) {
    audio.loudness.push_back(float(i));
    audio.alphaRatio.push_back(float(-i));
  }
  audio.loudnessSma3 = audio.loudness;
  audio.alphaRatioSma3 = audio.alphaRatio;
  auto frames = extractTakeFrames(motion, &audio, "demo.bvh");
  REQUIRE(frames.ok());
  CHECK(frames->inputs[5 * kInputDim + 182] == 5.0f);
  CHECK(frames->inputs[5 * kInputDim + 183] == -5.0f);
  CHECK(frames->inputs[25 * kInputDim + 182] == 0.0f); // past the end of the audio
}

TEST_CASE("a skeleton without a layout joint is refused by name") {
  DemoTakeOptions options;
  options.seconds = 1;
  Motion motion = generateDemoMotion(options);
  const int wrist = motion.skeleton.find("b_l_wrist_twist");
  REQUIRE(wrist >= 0);
  motion.skeleton.names[std::size_t(wrist)] = "b_l_wrist_roll";
  auto frames = extractTakeFrames(motion, nullptr, "odd.bvh");
  REQUIRE_FALSE(frames.ok());
  CHECK(frames.error().text() ==
        "odd.bvh: skeleton lacks joint 'b_l_wrist_twist' needed for finger synthesis");
}
