#include "core/motion/ForwardKinematics.h"
#include "core/synthesis/FingerEncoding.h"
#include "tests/core/synthesis/MixamoTakes.h"

#include <glm/geometric.hpp>

using namespace twh;
using namespace twh::test;

namespace {

double angleDegrees(const glm::dquat& a, const glm::dquat& b) {
  return glm::degrees(2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))));
}

} // namespace

TEST_CASE("the Mixamo skeleton has a layout of its own") {
  const SynthesisLayout& layout = mixamoSkeleton().layout;
  // Hips, Spine, Spine1, Spine2, Neck, Head; per side shoulder, arm, forearm, hand.
  CHECK(layout.upperBodyCount() == 14);
  CHECK(layout.inputDim() == 14 * 8 + 16);
  CHECK(layout.fingerJointCount() == 30); // 3 segments a finger; the *4 tips are helpers
  CHECK(layout.fingerNames.front() == "mixamorig:LeftHandThumb1");
  CHECK(layout.proximal[kLeft].size() == 5);
  CHECK(layout.distal[kRight].size() == 10);
  CHECK(layout.outputDim() == 2 * 2 * (5 * 4 + 10));
  CHECK_FALSE(layout.sameJoints(twhSynthesisSkeleton().layout));
}

TEST_CASE("a demo take carried to the Mixamo skeleton keeps its world rotations") {
  DemoTakeOptions options;
  options.seconds = 2;
  const Motion demo = generateDemoMotion(options);
  const Motion mixamo = mixamoTake(2, options.seed, demo.fps());
  REQUIRE(mixamo.frameCount == demo.frameCount);
  const Skeleton& m = mixamo.skeleton;
  const Skeleton& t = demo.skeleton;
  for (std::size_t f : {std::size_t(0), std::size_t(57), demo.frameCount - 1}) {
    const auto a = worldPose(mixamo, f), b = worldPose(demo, f);
    for (auto [mine, theirs] : {std::pair{"mixamorig:LeftHand", "b_l_wrist"},
                                {"mixamorig:RightForeArm", "b_r_forearm"},
                                {"mixamorig:Head", "b_head"},
                                {"mixamorig:LeftHandIndex3", "b_l_index3"},
                                {"mixamorig:RightHandThumb1", "b_r_thumb1"}})
      CHECK(angleDegrees(a[std::size_t(m.find(mine))].rotation,
                         b[std::size_t(t.find(theirs))].rotation) < 1e-4);
    CHECK(glm::length(a[std::size_t(m.find("mixamorig:Hips"))].translation -
                      b[std::size_t(t.find("b_root"))].translation) < 1e-6);
  }
}

TEST_CASE("fingers carried back to the take's skeleton keep their rotations to the hand") {
  const Motion mixamo = mixamoTake(2, 5, 30);
  const SynthesisSkeleton& twh = twhSynthesisSkeleton();
  auto mapping = mapSkeletons(twh, mixamo.skeleton, mixamoSkeleton().layout.roles, "m.bvh");
  REQUIRE(mapping.ok());
  // A model frame that turns every TWH finger joint by 10 degrees about its own Z.
  const std::size_t fingers = twh.layout.fingerJointCount();
  const std::vector<glm::dquat> model(fingers,
                                      glm::angleAxis(glm::radians(10.0), glm::dvec3(0, 0, 1)));
  const auto back = fingersToTake(model, 1, twh, mixamo.skeleton, *mapping);
  REQUIRE(back.size() == mapping->takeFingers.size());
  // Index1..3 take index1..3; the Mixamo thumb1 takes TWH thumb0 * thumb1 (thumb aligned
  // from the tip: Thumb3 = thumb3, Thumb2 = thumb2, Thumb1 = thumb1 after thumb0).
  CHECK(angleDegrees(back[3], model[5]) < 1e-9);
  CHECK(angleDegrees(back[0], model[0] * model[1]) < 1e-9);
  CHECK(angleDegrees(back[1], model[2]) < 1e-9);
}

TEST_CASE("a take without a role the model needs is refused by the role") {
  auto file = readBvh(familyFile("no_left_hand.bvh"));
  REQUIRE(file.ok());
  const Skeleton& skeleton = file->motion.skeleton;
  auto mapping =
      mapSkeletons(twhSynthesisSkeleton(), skeleton, inferJointRoles(skeleton), "no_left_hand.bvh");
  REQUIRE_FALSE(mapping.ok());
  CHECK(mapping.error().text() == "no_left_hand.bvh: the take's skeleton has no left hand (role "
                                  "hand, side left), which the model needs");
}

TEST_CASE("takes at 30, 60 and 120 fps give the model frames of the same take at 90 fps") {
  DemoTakeOptions options;
  options.seconds = 4;
  const Motion demo = generateDemoMotion(options);
  const SynthesisLayout& layout = twhSynthesisSkeleton().layout;
  const TakeFrames at90 = extractTakeFrames(demo, layout, nullptr);
  for (double fps : {30.0, 60.0, 120.0}) {
    INFO(fps);
    const TakeFrames frames = extractTakeFrames(resampleMotion(demo, fps), layout, nullptr);
    REQUIRE(frames.frames == at90.frames);
    CHECK(frames.hasFingers);
    double worst = 0;
    for (std::size_t i = 0; i < frames.inputs.size(); ++i)
      worst = std::max(worst, double(std::abs(frames.inputs[i] - at90.inputs[i])));
    CHECK(worst < 1e-3);
  }
}
