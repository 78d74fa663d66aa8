#include "core/motion/ForwardKinematics.h"
#include "core/motion/Rotation.h"
#include "core/synthesis/FingerEncoding.h"
#include "core/synthesis/FingerWriter.h"
#include "core/takes/DemoTakeGenerator.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

using namespace twh;

namespace {

double angleBetweenDegrees(const glm::dquat& a, const glm::dquat& b) {
  return glm::degrees(2.0 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))));
}

} // namespace

TEST_CASE("captured fingers -> outputs -> rotations reproduce the capture") {
  DemoTakeOptions options;
  options.seconds = 12;
  options.seed = 7;
  const Motion motion = generateDemoMotion(options);
  const SynthesisLayout layout =
      makeSynthesisLayout(motion.skeleton, inferJointRoles(motion.skeleton), "demo.bvh").value();
  const std::size_t kOutputDim = layout.outputDim(), kFingerValueDim = layout.fingerValueDim();
  const TakeFrames taken = extractTakeFrames(motion, layout, nullptr);
  const TakeFrames* frames = &taken;
  DistalAxisEstimator estimator(layout);
  estimator.add(*frames);
  const DistalAxes axes = estimator.axes();
  // The demo curls distal joints about their Z axis toward the palm.
  for (const glm::dvec3& axis : axes)
    CHECK(std::abs(axis.z) == Approx(1).margin(1e-3));

  const std::vector<float> outputs = encodeOutputs(*frames, layout, axes);
  REQUIRE(outputs.size() == frames->frames * kOutputDim);
  for (std::size_t i = 0; i < kFingerValueDim; ++i)
    CHECK(outputs[3 * kOutputDim + kFingerValueDim + i] ==
          Approx(outputs[3 * kOutputDim + i] - outputs[2 * kOutputDim + i]).margin(1e-6));

  const std::vector<glm::dquat> rotations =
      decodeFingerRotations(outputs, kOutputDim, frames->frames, layout, axes);
  auto written = writeFingerRotations(motion, layout.fingers, rotations, frames->frames);
  REQUIRE(written.ok());
  const SynthesisLayout* joints = &layout;
  double worst = 0.0;
  for (std::size_t k = 0; k < frames->frames; ++k)
    for (int joint : joints->fingers)
      worst = std::max(worst, angleBetweenDegrees(jointRotation(motion, 9 * k, joint),
                                                  jointRotation(*written, 9 * k, joint)));
  CHECK(worst < 0.1);

  // Every channel that is not a finger rotation is exactly as captured, on every frame.
  std::vector<bool> fingerChannel(motion.skeleton.channelCount, false);
  for (int joint : joints->fingers)
    for (auto index : motion.skeleton.sampling[std::size_t(joint)].rotationIndex)
      fingerChannel[std::size_t(index)] = true;
  std::size_t differing = 0;
  for (std::size_t f = 0; f < motion.frameCount; ++f)
    for (std::size_t c = 0; c < motion.skeleton.channelCount; ++c)
      if (!fingerChannel[c] && written->frame(f)[c] != motion.frame(f)[c]) ++differing;
  CHECK(differing == 0);
  // Between model frames the written rotation lies on the slerp arc of its neighbours.
  for (std::size_t k = 0; k + 1 < frames->frames; k += 7)
    for (int joint : joints->fingers) {
      const glm::dquat a = jointRotation(*written, 9 * k, joint);
      const glm::dquat b = jointRotation(*written, 9 * k + 9, joint);
      const glm::dquat mid = jointRotation(*written, 9 * k + 3, joint);
      CHECK(angleBetweenDegrees(a, mid) + angleBetweenDegrees(mid, b) ==
            Approx(angleBetweenDegrees(a, b)).margin(1e-4));
      CHECK(angleBetweenDegrees(a, mid) == Approx(angleBetweenDegrees(a, b) / 3).margin(1e-4));
    }
}

TEST_CASE("writing fingers refuses a wrong number of rotations") {
  DemoTakeOptions options;
  options.seconds = 2;
  const Motion motion = generateDemoMotion(options);
  const std::vector<int> fingers = inferJointRoles(motion.skeleton).fingerJoints();
  const std::vector<glm::dquat> rotations(5 * 32 + 1);
  auto written = writeFingerRotations(motion, fingers, rotations, 5);
  REQUIRE_FALSE(written.ok());
  CHECK(written.error().message == "finger rotations: expected 5 x 32 rotations, got 161");
}
