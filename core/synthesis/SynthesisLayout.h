#pragma once

#include "core/Error.h"
#include "core/motion/JointRoles.h"
#include "core/motion/Skeleton.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

// The model frame layout shared by training and inference (10 frames a second), built at
// run time from a skeleton's joint roles, so that any skeleton with a head, two hands and
// fingers has one. U upper-body joints and, per hand, P proximal and D distal finger joints
// (TWH: U = 21, P = 6, D = 10, so 184 inputs and 136 outputs).
//
// Inputs, 8U + 16 values a frame:
//   [0, 4U)       the upper-body joints (the spine chain, then the left and the right arm
//                 chains), rotation local to the parent as a quaternion (w, x, y, z),
//                 sign-continuous over time (frame 0 has w >= 0)
//   [4U, 8U)      their velocities q[t] - q[t-1] (zero on frame 0), same order
//   [8U, 8U+7)    head-to-left-wrist transform: translation x, y, z (cm), rotation w, x, y, z
//   [8U+7, 8U+14) head-to-right-wrist transform, same
//   8U+14         loudness, 8U+15 alpha ratio (GeMAPS _sma3, resampleTrack to 10 fps; 0 past
//                 the end of the audio or without audio)
// Outputs, 2V values a frame, V = sum over the hands of 4P + D:
//   [0, V)        per hand, left then right: its proximal joints as quaternions, then its
//                 distal joints as one angle in radians about the joint's fixed axis
//                 (DistalAxes). The last two joints of each finger chain are distal (they
//                 bend about one axis), the others proximal.
//   [V, 2V)       their velocities v[t] - v[t-1] (training targets only; zero on frame 0)

namespace twh {

inline constexpr double kModelFps = 10.0;

/// One finger's joints: `count` entries of SynthesisLayout::fingers from `first`.
struct FingerChainRange {
  std::size_t hand = 0; ///< kLeft / kRight
  std::size_t first = 0;
  std::size_t count = 0;
};

/// Which joints of a skeleton the pipeline reads and writes, and where their values lie.
struct SynthesisLayout {
  SkeletonRoles roles; ///< what the layout was built from
  std::vector<int> upperBody;
  std::vector<int> fingers;             ///< roles.fingerJoints(): left hand first, thumb..pinky
  std::vector<FingerChainRange> chains; ///< left hand's then right hand's, thumb..pinky
  std::array<std::vector<std::size_t>, 2> proximal; ///< per hand, indices into `fingers`
  std::array<std::vector<std::size_t>, 2> distal;   ///< per hand, indices into `fingers`
  int head = -1;
  std::array<int, 2> wrists{-1, -1};
  std::vector<std::string> upperBodyNames; ///< the skeleton's names of `upperBody`
  std::vector<std::string> fingerNames;    ///< the skeleton's names of `fingers`

  std::size_t upperBodyCount() const { return upperBody.size(); }
  std::size_t fingerJointCount() const { return fingers.size(); }
  std::size_t distalCount() const { return distal[0].size() + distal[1].size(); }
  std::size_t fingertipCount() const { return chains.size(); }
  std::size_t inputDim() const { return upperBody.size() * 8 + 14 + 2; }
  /// Where a hand's values start in an output frame, and how many it has.
  std::size_t handOffset(std::size_t hand) const { return hand == 0 ? 0 : handValueDim(0); }
  std::size_t handValueDim(std::size_t hand) const {
    return proximal[hand].size() * 4 + distal[hand].size();
  }
  std::size_t fingerValueDim() const { return handValueDim(0) + handValueDim(1); }
  std::size_t outputDim() const { return 2 * fingerValueDim(); }

  /// Names of the outputs ("b_l_thumb0.w", "b_l_index2.angle", "d.b_l_index2.angle") and
  /// of the inputs ("b_root.w", "d.b_root.w", "head>l_wrist.tx", "loudness", ...).
  std::vector<std::string> outputNames() const;
  std::vector<std::string> inputNames() const;
  /// The distal joints' names, left hand then right, in output order.
  std::vector<std::string> distalNames() const;
  /// Whether two layouts read and write joints of the same names in the same places (a
  /// take of the model's own skeleton needs no retargeting).
  bool sameJoints(const SynthesisLayout& other) const;
  /// FNV-1a 64 of the input and output names: equal for layouts with the same joints.
  std::uint64_t fingerprint() const;
};

/// "left hand (role hand, side left)", "head (role head)": a role as errors name it.
std::string describeRole(JointRole role, BodySide side = BodySide::Center);

/// The layout of a skeleton with these roles. Refuses a skeleton without a pelvis, a head,
/// either hand or the fingers of either hand, naming the role and `file`.
Result<SynthesisLayout> makeSynthesisLayout(const Skeleton& skeleton, SkeletonRoles roles,
                                            const std::string& file);

/// The roles of a take's skeleton (loadJointRoles: a roles file beside it counts) and the
/// layout they give.
Result<SynthesisLayout> loadSynthesisLayout(const Skeleton& skeleton, const std::string& bvhPath);

/// A skeleton a model was trained on, with its layout (the model file records both).
struct SynthesisSkeleton {
  Skeleton skeleton;
  SynthesisLayout layout;
};

/// Whether two skeletons have the same hierarchy, bind pose (offsets and end sites) and
/// roles: what a model file records of its skeleton.
bool sameSkeleton(const SynthesisSkeleton& a, const SynthesisSkeleton& b);

/// The skeleton of a BVH file (its HIERARCHY alone: the motion is not read) with its roles
/// (loadJointRoles) and layout. Refuses an unreadable file and what loadSynthesisLayout
/// refuses.
Result<SynthesisSkeleton> readSynthesisSkeleton(const std::filesystem::path& bvh);

/// The TWH skeleton (core/takes/TwhHierarchy.h) with its inferred roles: the skeleton of
/// every model file that records none.
const SynthesisSkeleton& twhSynthesisSkeleton();

} // namespace twh
