#include "core/motion/ForwardKinematics.h"

#include "core/motion/Rotation.h"

namespace twh {

namespace {

glm::dquat composeRotation(const JointSampling& s, const double* values) {
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  for (std::uint8_t r = 0; r < s.rotationCount; ++r)
    q = q * axisRotation(s.rotationAxis[r], values[s.rotationIndex[r]]);
  return q;
}

} // namespace

glm::dquat jointRotation(const Motion& motion, std::size_t frame, int joint) {
  return composeRotation(motion.skeleton.sampling[std::size_t(joint)], motion.frame(frame).data());
}

void sampleLocalPose(const Motion& motion, std::size_t frame, std::span<Transform> locals) {
  const Skeleton& skeleton = motion.skeleton;
  const double* values = motion.values.data() + frame * skeleton.channelCount;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const JointSampling& s = skeleton.sampling[j];
    Transform& local = locals[j];
    local.translation = skeleton.offsets[j];
    for (int a = 0; a < 3; ++a)
      if (s.position[a] >= 0) local.translation[a] = values[s.position[a]];
    local.rotation = composeRotation(s, values);
  }
}

bool ForwardKinematics::run() const {
  if (locals.size() != parents.size() || worlds.size() != parents.size()) return false;
  for (std::size_t j = 0; j < parents.size(); ++j) {
    const std::int32_t parent = parents[j];
    worlds[j] = (parent < 0 ? root : worlds[std::size_t(parent)]) * locals[j];
  }
  return true;
}

std::vector<Transform> worldPose(const Motion& motion, std::size_t frame) {
  const std::size_t n = motion.skeleton.jointCount();
  std::vector<Transform> locals(n), worlds(n);
  sampleLocalPose(motion, frame, locals);
  ForwardKinematics{motion.skeleton.parents, locals, worlds}.run();
  return worlds;
}

void worldPoses(const Motion& motion, std::size_t first, std::size_t count,
                std::span<Transform> out) {
  const std::size_t n = motion.skeleton.jointCount();
  std::vector<Transform> locals(n);
  for (std::size_t f = 0; f < count; ++f) {
    sampleLocalPose(motion, first + f, locals);
    ForwardKinematics{motion.skeleton.parents, locals, out.subspan(f * n, n)}.run();
  }
}

std::vector<glm::dvec3> endSitePositions(const Skeleton& skeleton,
                                         std::span<const Transform> worlds) {
  std::vector<glm::dvec3> out;
  out.reserve(skeleton.endSites.size());
  for (const EndSite& site : skeleton.endSites)
    out.push_back(worlds[std::size_t(site.parent)].apply(site.offset));
  return out;
}

} // namespace twh
