#include "core/synthesis/FingerChains.h"

#include "core/motion/ForwardKinematics.h"

namespace twh {

namespace {

/// Where each chain's fingertip is: an End Site, or a tip joint.
struct Fingertip {
  int endSite = -1;
  int joint = -1;
};

Result<std::vector<Fingertip>> findTips(const Skeleton& skeleton, const SynthesisLayout& layout,
                                        const std::string& file) {
  std::vector<Fingertip> out;
  const auto name = [&](int joint) { return skeleton.names[std::size_t(joint)]; };
  for (const FingerChainRange& chain : layout.chains) {
    for (std::size_t k = 0; k < chain.count; ++k) {
      const int joint = layout.fingers[chain.first + k];
      const int parent = k == 0 ? layout.wrists[chain.hand] : layout.fingers[chain.first + k - 1];
      if (skeleton.parents[std::size_t(joint)] != parent)
        return Error{file, 0,
                     "finger joint '" + name(joint) + "' is not a child of '" + name(parent) + "'"};
    }
    const int last = layout.fingers[chain.first + chain.count - 1];
    Fingertip tip;
    for (std::size_t e = 0; e < skeleton.endSites.size() && tip.endSite < 0; ++e)
      if (skeleton.endSites[e].parent == last) tip.endSite = int(e);
    const std::vector<int> children = skeleton.children(last);
    if (tip.endSite < 0 && children.size() == 1 && skeleton.children(children[0]).empty())
      tip.joint = children[0];
    if (tip.endSite < 0 && tip.joint < 0)
      return Error{file, 0, "finger joint '" + name(last) + "' has no End Site"};
    out.push_back(tip);
  }
  return out;
}

FingerChains chainsAt(const Motion& motion, const SynthesisLayout& layout,
                      const std::vector<Fingertip>& tips, std::span<const Transform> locals) {
  FingerChains out;
  for (int joint : layout.fingers)
    out.joints.push_back(locals[std::size_t(joint)].translation);
  for (const Fingertip& tip : tips)
    out.tips.push_back(tip.endSite >= 0 ? motion.skeleton.endSites[std::size_t(tip.endSite)].offset
                                        : locals[std::size_t(tip.joint)].translation);
  return out;
}

} // namespace

Result<FingerChains> readFingerChains(const Motion& motion, const SynthesisLayout& layout,
                                      const std::string& file) {
  auto tips = findTips(motion.skeleton, layout, file);
  if (!tips) return tips.error();
  if (motion.frameCount == 0) return Error{file, 0, "the take has no frames"};
  std::vector<Transform> locals(motion.skeleton.jointCount());
  sampleLocalPose(motion, 0, locals);
  return chainsAt(motion, layout, *tips, locals);
}

Result<std::vector<glm::dvec3>> fingertipTrack(const Motion& motion, const SynthesisLayout& layout,
                                               const std::string& file) {
  auto tips = findTips(motion.skeleton, layout, file);
  if (!tips) return tips.error();
  std::vector<glm::dvec3> out;
  out.reserve(motion.frameCount * layout.fingertipCount());
  std::vector<Transform> locals(motion.skeleton.jointCount());
  std::vector<glm::dquat> rotations(layout.fingerJointCount());
  for (std::size_t f = 0; f < motion.frameCount; ++f) {
    sampleLocalPose(motion, f, locals);
    for (std::size_t i = 0; i < rotations.size(); ++i)
      rotations[i] = locals[std::size_t(layout.fingers[i])].rotation;
    const auto positions =
        fingertipPositions(chainsAt(motion, layout, *tips, locals), layout, rotations);
    out.insert(out.end(), positions.begin(), positions.end());
  }
  return out;
}

std::vector<glm::dvec3> fingertipPositions(const FingerChains& chains,
                                           const SynthesisLayout& layout,
                                           std::span<const glm::dquat> rotations) {
  std::vector<glm::dvec3> out;
  out.reserve(layout.chains.size());
  for (std::size_t c = 0; c < layout.chains.size(); ++c) {
    const FingerChainRange& chain = layout.chains[c];
    Transform pose;
    for (std::size_t i = chain.first; i < chain.first + chain.count; ++i)
      pose = pose * Transform{rotations[i], chains.joints[i]};
    out.push_back(pose.apply(chains.tips[c]));
  }
  return out;
}

} // namespace twh
