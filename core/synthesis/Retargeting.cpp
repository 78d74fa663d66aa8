#include "core/synthesis/Retargeting.h"

#include "core/motion/ForwardKinematics.h"
#include "core/motion/Resample.h"
#include "core/motion/Rotation.h"

#include <cmath>
#include <functional>

namespace twh {

namespace {

constexpr JointRole kBodyRoles[] = {JointRole::Pelvis, JointRole::Spine,    JointRole::Neck,
                                    JointRole::Head,   JointRole::Clavicle, JointRole::UpperArm,
                                    JointRole::Twist,  JointRole::Forearm,  JointRole::Hand};
constexpr BodySide kSides[] = {BodySide::Left, BodySide::Right};

bool required(JointRole role) {
  return role == JointRole::Pelvis || role == JointRole::Head || role == JointRole::UpperArm ||
         role == JointRole::Forearm || role == JointRole::Hand;
}

/// The joints of one role and side, in topological order (along their chain).
std::vector<int> jointsOf(const SkeletonRoles& roles, JointRole role, BodySide side) {
  std::vector<int> out;
  for (std::size_t j = 0; j < roles.joints.size(); ++j)
    if (roles.joints[j].role == role && roles.joints[j].side == side) out.push_back(int(j));
  return out;
}

/// The finger chain of `roles`' hand `hand` named `finger`, or null.
const std::vector<int>* fingerChain(const SkeletonRoles& roles, std::size_t hand,
                                    FingerName finger) {
  for (const std::vector<int>& chain : roles.fingers[hand])
    if (roles.joints[std::size_t(chain.front())].finger == finger) return &chain;
  return nullptr;
}

} // namespace

Result<SkeletonMapping> mapSkeletons(const SynthesisSkeleton& model, const Skeleton& take,
                                     const SkeletonRoles& takeRoles, const std::string& file) {
  const SkeletonRoles& modelRoles = model.layout.roles;
  const auto refuse = [&](JointRole role, BodySide side) {
    return Error{file, 0,
                 "the take's skeleton has no " + describeRole(role, side) +
                     ", which the model needs"};
  };
  SkeletonMapping out;
  out.modelFromTake.assign(model.skeleton.jointCount(), -1);
  out.unmatchedLocal.assign(model.skeleton.jointCount(), glm::dquat(1, 0, 0, 0));
  for (JointRole role : kBodyRoles)
    for (BodySide side : {BodySide::Center, BodySide::Left, BodySide::Right}) {
      const std::vector<int> to = jointsOf(modelRoles, role, side);
      if (to.empty()) continue;
      const std::vector<int> from = jointsOf(takeRoles, role, side);
      if (from.empty()) {
        if (required(role)) return refuse(role, side);
        continue;
      }
      // Model joint i of M sits (i + 1) / M along its chain; it takes the take joint nearest
      // that fraction of the take's chain.
      for (std::size_t i = 0; i < to.size(); ++i) {
        const long nearest = std::lround(double(i + 1) * double(from.size()) / double(to.size()));
        out.modelFromTake[std::size_t(to[i])] = from[std::size_t(std::max(1L, nearest) - 1)];
      }
    }
  out.takeFingers = takeRoles.fingerJoints();
  out.takeFingerFromModel.assign(out.takeFingers.size(), -1);
  std::vector<int> takeFingerIndex(take.jointCount(), -1);
  for (std::size_t i = 0; i < out.takeFingers.size(); ++i)
    takeFingerIndex[std::size_t(out.takeFingers[i])] = int(i);
  for (std::size_t hand : {kLeft, kRight}) {
    if (takeRoles.fingers[hand].empty()) return refuse(JointRole::Finger, kSides[hand]);
    for (const FingerChainRange& chain : model.layout.chains) {
      if (chain.hand != hand) continue;
      const FingerName finger =
          modelRoles.joints[std::size_t(model.layout.fingers[chain.first])].finger;
      const std::vector<int>* from = fingerChain(takeRoles, hand, finger);
      if (!from) continue;
      for (std::size_t k = 0; k < std::min(chain.count, from->size()); ++k) {
        const int takeJoint = (*from)[from->size() - 1 - k];
        const std::size_t modelFinger = chain.first + chain.count - 1 - k;
        out.takeFingerFromModel[std::size_t(takeFingerIndex[std::size_t(takeJoint)])] =
            int(modelFinger);
        out.modelFromTake[std::size_t(model.layout.fingers[modelFinger])] = takeJoint;
      }
    }
  }
  return out;
}

void restUnmatchedAtMean(SkeletonMapping& mapping, const SynthesisLayout& layout,
                         std::span<const float> inputMean) {
  for (std::size_t i = 0; i < layout.upperBody.size() && 4 * i + 3 < inputMean.size(); ++i) {
    const auto joint = std::size_t(layout.upperBody[i]);
    if (mapping.modelFromTake[joint] >= 0) continue;
    const glm::dquat mean(inputMean[4 * i], inputMean[4 * i + 1], inputMean[4 * i + 2],
                          inputMean[4 * i + 3]);
    if (glm::length(mean) > 1e-6) mapping.unmatchedLocal[joint] = glm::normalize(mean);
  }
}

namespace {

/// Carries frame `f` of `take` to the model's skeleton: local transforms on the model's
/// offsets (`takeWorlds` and `worlds` are scratch, one per joint of each skeleton).
class PoseCarrier {
public:
  PoseCarrier(const Motion& take, const SynthesisSkeleton& model, const SkeletonMapping& mapping)
      : take_(take), target_(model.skeleton), mapping_(mapping),
        takeLocals_(take.skeleton.jointCount()), takeWorlds_(takeLocals_.size()),
        worlds_(target_.jointCount()) {}

  void operator()(std::size_t f, std::span<Transform> locals) {
    sampleLocalPose(take_, f, takeLocals_);
    ForwardKinematics{take_.skeleton.parents, takeLocals_, takeWorlds_}.run();
    for (std::size_t j = 0; j < target_.jointCount(); ++j) {
      const int parent = target_.parents[j];
      const glm::dquat parentWorld =
          parent < 0 ? glm::dquat(1, 0, 0, 0) : worlds_[std::size_t(parent)];
      const int from = mapping_.modelFromTake[j];
      worlds_[j] = from < 0 ? parentWorld * mapping_.unmatchedLocal[j]
                            : takeWorlds_[std::size_t(from)].rotation;
      locals[j] = Transform{glm::conjugate(parentWorld) * worlds_[j], target_.offsets[j]};
    }
  }

  /// The take's pelvis in the world at the last frame carried.
  glm::dvec3 pelvis(int takePelvis) const {
    return takeWorlds_[std::size_t(takePelvis)].translation;
  }

private:
  const Motion& take_;
  const Skeleton& target_;
  const SkeletonMapping& mapping_;
  std::vector<Transform> takeLocals_, takeWorlds_;
  std::vector<glm::dquat> worlds_;
};

} // namespace

TakeFrames retargetedFrames(const Motion& take, const SynthesisSkeleton& model,
                            const SkeletonMapping& mapping, const FeatureTrack* audio10) {
  const Motion slow = resampleMotion(take, kModelFps);
  PoseCarrier carry(slow, model, mapping);
  return framesFromPoses(model.layout, model.skeleton.parents, slow.frameCount, std::ref(carry),
                         audio10);
}

Motion retargetMotion(const Motion& take, const SynthesisSkeleton& model,
                      const SkeletonMapping& mapping) {
  const Skeleton& target = model.skeleton;
  Motion out;
  out.skeleton = target;
  out.frameTime = take.frameTime;
  out.frameCount = take.frameCount;
  out.values.assign(take.frameCount * target.channelCount, 0.0);
  PoseCarrier carry(take, model, mapping);
  std::vector<Transform> locals(target.jointCount());
  const int root = model.layout.roles.pelvis;
  const int takeRoot = mapping.modelFromTake[std::size_t(root)];
  for (std::size_t f = 0; f < take.frameCount; ++f) {
    carry(f, locals);
    locals[std::size_t(root)].translation = carry.pelvis(takeRoot);
    auto row = out.frame(f);
    for (std::size_t j = 0; j < target.jointCount(); ++j) {
      const JointSampling& s = target.sampling[j];
      for (std::size_t axis = 0; axis < 3; ++axis)
        if (s.position[axis] >= 0)
          row[std::size_t(s.position[axis])] = j == std::size_t(root)
                                                   ? locals[j].translation[int(axis)]
                                                   : target.offsets[j][int(axis)];
      const auto angles = quatToEuler(locals[j].rotation, {s.rotationAxis.data(), s.rotationCount});
      for (std::size_t r = 0; r < s.rotationCount; ++r)
        row[std::size_t(s.rotationIndex[r])] =
            f > 0 ? unwrapDegrees(angles[r], out.frame(f - 1)[std::size_t(s.rotationIndex[r])])
                  : angles[r];
    }
  }
  return out;
}

std::vector<glm::dquat> fingersToTake(std::span<const glm::dquat> modelFingers, std::size_t frames,
                                      const SynthesisSkeleton& model, const Skeleton& take,
                                      const SkeletonMapping& mapping) {
  const SynthesisLayout& layout = model.layout;
  const std::size_t modelCount = layout.fingerJointCount(), takeCount = mapping.takeFingers.size();
  std::vector<glm::dquat> out(frames * takeCount);
  // Rotations relative to the hand, per joint of each skeleton (identity off the fingers).
  std::vector<glm::dquat> modelRelative(model.skeleton.jointCount(), glm::dquat(1, 0, 0, 0));
  std::vector<glm::dquat> takeRelative(take.jointCount(), glm::dquat(1, 0, 0, 0));
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t i = 0; i < modelCount; ++i) {
      const auto joint = std::size_t(layout.fingers[i]);
      const int parent = model.skeleton.parents[joint];
      modelRelative[joint] =
          (parent >= 0 ? modelRelative[std::size_t(parent)] : glm::dquat(1, 0, 0, 0)) *
          modelFingers[f * modelCount + i];
    }
    for (std::size_t i = 0; i < takeCount; ++i) {
      const auto joint = std::size_t(mapping.takeFingers[i]);
      const int above = take.parents[joint];
      const glm::dquat parent =
          above >= 0 ? takeRelative[std::size_t(above)] : glm::dquat(1, 0, 0, 0);
      const int from = mapping.takeFingerFromModel[i];
      takeRelative[joint] =
          from < 0 ? parent : modelRelative[std::size_t(layout.fingers[std::size_t(from)])];
      out[f * takeCount + i] = glm::conjugate(parent) * takeRelative[joint];
    }
  }
  return out;
}

} // namespace twh
