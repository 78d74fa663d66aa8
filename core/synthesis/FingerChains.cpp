#include "core/synthesis/FingerChains.h"

#include "core/motion/ForwardKinematics.h"

namespace twh {

namespace {

/// The skeleton's finger joints and, per chain, the End Site of its last joint.
struct ChainJoints {
  SkeletonJoints joints;
  std::array<std::size_t, kFingertipCount> endSites{};
};

Result<ChainJoints> findChains(const Skeleton& skeleton, const std::string& file) {
  auto joints = findSkeletonJoints(skeleton, file);
  if (!joints) return joints.error();
  ChainJoints out{*joints, {}};
  const std::vector<std::string> names = fingerJointNames();
  for (std::size_t hand = 0; hand < 2; ++hand) {
    const int wrist = hand == 0 ? joints->leftWrist : joints->rightWrist;
    for (std::size_t c = 0; c < kChainFirst.size(); ++c) {
      for (int k = kChainFirst[c]; k <= kChainLast[c]; ++k) {
        const std::size_t i = hand * 16 + std::size_t(k);
        const int parent = k == kChainFirst[c] ? wrist : joints->fingers[i - 1];
        if (skeleton.parents[std::size_t(joints->fingers[i])] != parent)
          return Error{file, 0,
                       "finger joint '" + names[i] + "' is not a child of '" +
                           skeleton.names[std::size_t(parent)] + "'"};
      }
      const std::size_t last = hand * 16 + std::size_t(kChainLast[c]);
      bool found = false;
      for (std::size_t e = 0; e < skeleton.endSites.size() && !found; ++e)
        if (skeleton.endSites[e].parent == joints->fingers[last]) {
          out.endSites[hand * kChainFirst.size() + c] = e;
          found = true;
        }
      if (!found) return Error{file, 0, "finger joint '" + names[last] + "' has no End Site"};
    }
  }
  return out;
}

FingerChains chainsAt(const Motion& motion, const ChainJoints& chains,
                      std::span<const Transform> locals) {
  FingerChains out;
  for (std::size_t i = 0; i < kFingerJointCount; ++i)
    out.joints[i] = locals[std::size_t(chains.joints.fingers[i])].translation;
  for (std::size_t c = 0; c < kFingertipCount; ++c)
    out.tips[c] = motion.skeleton.endSites[chains.endSites[c]].offset;
  return out;
}

} // namespace

Result<FingerChains> readFingerChains(const Motion& motion, const std::string& file) {
  auto chains = findChains(motion.skeleton, file);
  if (!chains) return chains.error();
  if (motion.frameCount == 0) return Error{file, 0, "the take has no frames"};
  std::vector<Transform> locals(motion.skeleton.jointCount());
  sampleLocalPose(motion, 0, locals);
  return chainsAt(motion, *chains, locals);
}

Result<std::vector<glm::dvec3>> fingertipTrack(const Motion& motion, const std::string& file) {
  auto chains = findChains(motion.skeleton, file);
  if (!chains) return chains.error();
  std::vector<glm::dvec3> out;
  out.reserve(motion.frameCount * kFingertipCount);
  std::vector<Transform> locals(motion.skeleton.jointCount());
  std::array<glm::dquat, kFingerJointCount> rotations;
  for (std::size_t f = 0; f < motion.frameCount; ++f) {
    sampleLocalPose(motion, f, locals);
    for (std::size_t i = 0; i < kFingerJointCount; ++i)
      rotations[i] = locals[std::size_t(chains->joints.fingers[i])].rotation;
    const auto tips = fingertipPositions(chainsAt(motion, *chains, locals), rotations);
    out.insert(out.end(), tips.begin(), tips.end());
  }
  return out;
}

std::array<glm::dvec3, kFingertipCount> fingertipPositions(const FingerChains& chains,
                                                           std::span<const glm::dquat> rotations) {
  std::array<glm::dvec3, kFingertipCount> out{};
  for (std::size_t hand = 0; hand < 2; ++hand)
    for (std::size_t c = 0; c < kChainFirst.size(); ++c) {
      Transform pose;
      for (int k = kChainFirst[c]; k <= kChainLast[c]; ++k) {
        const std::size_t i = hand * 16 + std::size_t(k);
        pose = pose * Transform{rotations[i], chains.joints[i]};
      }
      const std::size_t tip = hand * kChainFirst.size() + c;
      out[tip] = pose.apply(chains.tips[tip]);
    }
  return out;
}

} // namespace twh
