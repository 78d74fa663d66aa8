#include "core/motion/ForwardKinematics.h"
#include "core/synthesis/TakeFrames.h"
#include "core/takes/DemoTakeGenerator.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

using namespace twh;

namespace {

SynthesisLayout layoutOf(const Skeleton& skeleton) {
  return makeSynthesisLayout(skeleton, inferJointRoles(skeleton), "demo.bvh").value();
}

} // namespace

TEST_CASE("the layout of the TWH skeleton has the documented sizes and names") {
  const SynthesisLayout& layout = twhSynthesisSkeleton().layout;
  CHECK(layout.inputDim() == 184);
  CHECK(layout.outputDim() == 136);
  CHECK(layout.inputNames().size() == 184);
  CHECK(layout.outputNames().size() == 136);
  CHECK(layout.inputNames()[0] == "b_root.w");
  CHECK(layout.inputNames()[84] == "d.b_root.w");
  CHECK(layout.inputNames()[168] == "head>l_wrist.tx");
  CHECK(layout.inputNames()[183] == "alpha_ratio");
  CHECK(layout.outputNames()[0] == "b_l_thumb0.w");
  CHECK(layout.outputNames()[24] == "b_l_thumb2.angle");
  CHECK(layout.outputNames()[34] == "b_r_thumb0.w");
  CHECK(layout.outputNames()[68] == "d.b_l_thumb0.w");
  // Exactly the joints and order of the name-based layout it replaces.
  const std::vector<std::string> upperBody = {
      "b_root",        "b_spine0",    "b_spine1",        "b_spine2",    "b_spine3",
      "b_neck0",       "b_head",      "b_l_shoulder",    "p_l_scap",    "b_l_arm",
      "b_l_arm_twist", "b_l_forearm", "b_l_wrist_twist", "b_l_wrist",   "b_r_shoulder",
      "p_r_scap",      "b_r_arm",     "b_r_arm_twist",   "b_r_forearm", "b_r_wrist_twist",
      "b_r_wrist"};
  CHECK(layout.upperBodyNames == upperBody);
  std::vector<std::string> fingers;
  for (const char* side : {"b_l_", "b_r_"})
    for (const char* finger :
         {"thumb0", "thumb1", "thumb2", "thumb3", "index1", "index2", "index3", "middle1",
          "middle2", "middle3", "ring1", "ring2", "ring3", "pinky1", "pinky2", "pinky3"})
      fingers.push_back(std::string(side) + finger);
  CHECK(layout.fingerNames == fingers);
  const std::vector<std::size_t> proximal = {0, 1, 4, 7, 10, 13};
  const std::vector<std::size_t> distal = {2, 3, 5, 6, 8, 9, 11, 12, 14, 15};
  CHECK(layout.proximal[0] == proximal);
  CHECK(layout.distal[0] == distal);
  CHECK(layout.fingertipCount() == 10);
  CHECK(layout.head == twhSynthesisSkeleton().skeleton.find("b_head"));
  CHECK(layout.wrists[1] == twhSynthesisSkeleton().skeleton.find("b_r_wrist"));
}

TEST_CASE("model frames of a demo take follow the layout") {
  DemoTakeOptions options;
  options.seconds = 6;
  const Motion motion = generateDemoMotion(options);
  const SynthesisLayout layout = layoutOf(motion.skeleton);
  const std::size_t kInputDim = layout.inputDim();
  const TakeFrames taken = extractTakeFrames(motion, layout, nullptr);
  const TakeFrames* frames = &taken;
  REQUIRE(frames->frames == 60);
  CHECK(frames->hasFingers);
  const SynthesisLayout* joints = &layout;
  for (std::size_t f = 1; f < frames->frames; ++f) {
    const float* row = frames->inputs.data() + f * kInputDim;
    const float* prev = row - kInputDim;
    for (std::size_t j = 0; j < layout.upperBodyCount(); ++j) {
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
      world[std::size_t(joints->head)].inverse() * world[std::size_t(joints->wrists[kRight])];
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
  const TakeFrames frames = extractTakeFrames(motion, layoutOf(motion.skeleton), &audio);
  CHECK(frames.inputs[5 * 184 + 182] == 5.0f);
  CHECK(frames.inputs[5 * 184 + 183] == -5.0f);
  CHECK(frames.inputs[25 * 184 + 182] == 0.0f); // past the end of the audio
}

TEST_CASE("a skeleton without a role of the layout is refused by the role") {
  DemoTakeOptions options;
  options.seconds = 1;
  const Motion motion = generateDemoMotion(options);
  SkeletonRoles roles = inferJointRoles(motion.skeleton);
  for (JointRoleInfo& joint : roles.joints)
    if (joint.role == JointRole::Hand && joint.side == BodySide::Left)
      joint.role = JointRole::Other;
  roles.index(motion.skeleton);
  auto layout = makeSynthesisLayout(motion.skeleton, roles, "odd.bvh");
  REQUIRE_FALSE(layout.ok());
  CHECK(layout.error().text() == "odd.bvh: the skeleton has no left hand (role hand, side left), "
                                 "which finger synthesis needs");
}
