#pragma once

#include "core/Error.h"
#include "core/features/FeatureTrack.h"
#include "core/motion/JointRoles.h"
#include "core/motion/Motion.h"
#include "core/synthesis/SynthesisLayout.h"
#include "core/synthesis/TakeFrames.h"

#include <glm/gtc/quaternion.hpp>
#include <span>
#include <string>
#include <vector>

// Carrying motion between a take's skeleton and the skeleton a model was trained on,
// through the two bind poses: a BVH bind pose has identity rotations, so world rotations
// relative to the bind poses are the world rotations, and a joint takes its counterpart's
// world rotation, its local one being inverse(parent world) * world. Joints are matched by
// role: pelvis, head, and per side hand, forearm and upper arm one to one; the joints of a
// spine, neck, clavicle or twist chain spread evenly over the other skeleton's joints of
// that role;
// fingers by finger and segment, aligned from the fingertip inwards. Joints without a
// counterpart (twists, a fourth spine or thumb joint) take the local rotation the model saw
// on average in training where that is known (restUnmatchedAtMean), else their bind
// rotation (identity): an input the model never saw would throw its output off.

namespace twh {

/// Which joint of one skeleton each joint of the other takes its rotation from.
struct SkeletonMapping {
  /// Per joint of the model's skeleton, the take joint it takes its world rotation from
  /// (-1: none, identity local rotation).
  std::vector<int> modelFromTake;
  /// Per finger joint of the take (SkeletonRoles::fingerJoints() order), the index into the
  /// model layout's finger joints it takes its rotation from (-1: none).
  std::vector<int> takeFingerFromModel;
  std::vector<int> takeFingers; ///< the take's finger joints, fingerJoints() order
  /// Per joint of the model's skeleton, the local rotation it takes without a counterpart.
  std::vector<glm::dquat> unmatchedLocal;
};

/// Maps a take's skeleton onto a model's. Refuses a take without a role the model needs (the
/// pelvis, the head, and per side the upper arm, forearm, hand and fingers): "the take's
/// skeleton has no left hand (role hand, side left), which the model needs" (`file` names
/// the take).
Result<SkeletonMapping> mapSkeletons(const SynthesisSkeleton& model, const Skeleton& take,
                                     const SkeletonRoles& takeRoles, const std::string& file);

/// Gives the model's upper-body joints without a counterpart the mean of their training
/// inputs (`inputMean`: the model's input normalisation, the layout's input order) as their
/// local rotation, so that they read as the model expects and the joints below them keep
/// their carried world rotations.
void restUnmatchedAtMean(SkeletonMapping& mapping, const SynthesisLayout& layout,
                         std::span<const float> inputMean);

/// The model frames (10 fps) of a take carried over to the model's skeleton: the take
/// resampled to 10 fps, each frame's world rotations carried to the model's joints (on the
/// model's bone offsets), then framesFromPoses with the model's layout.
TakeFrames retargetedFrames(const Motion& take, const SynthesisSkeleton& model,
                            const SkeletonMapping& mapping, const FeatureTrack* audio10);

/// The take's motion on the model's skeleton, at the take's rate: each frame's world
/// rotations carried over as retargetedFrames does, written as Euler angles in each
/// joint's channel order; the root's position channels follow the take's pelvis, other
/// position channels keep the OFFSETs. The model's skeleton must have channels (read from
/// a BVH file). For making takes of one skeleton out of another (tests, benchmarks).
Motion retargetMotion(const Motion& take, const SynthesisSkeleton& model,
                      const SkeletonMapping& mapping);

/// The model's finger rotations (frames x the model layout's finger joints, local) carried
/// back to the take's finger joints (frames x mapping.takeFingers, local): each take finger
/// joint takes the rotation relative to the hand of its model counterpart. Joints between
/// a hand and its fingers (metacarpal helpers that are not fingers) count as unrotated.
std::vector<glm::dquat> fingersToTake(std::span<const glm::dquat> modelFingers, std::size_t frames,
                                      const SynthesisSkeleton& model, const Skeleton& take,
                                      const SkeletonMapping& mapping);

} // namespace twh
