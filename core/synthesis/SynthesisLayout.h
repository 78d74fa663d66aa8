#pragma once

#include "core/Error.h"
#include "core/motion/Skeleton.h"

#include <array>
#include <cstddef>
#include <string>
#include <vector>

// The model frame layout shared by training and inference (10 frames a second).
//
// Inputs, 184 values a frame:
//   [0, 84)    the 21 upper-body joints of kUpperBodyJoints, rotation local to the parent as
//              a quaternion (w, x, y, z), sign-continuous over time (frame 0 has w >= 0)
//   [84, 168)  their velocities q[t] - q[t-1] (zero on frame 0), same order
//   [168, 175) head-to-left-wrist transform: translation x, y, z (cm), rotation w, x, y, z
//   [175, 182) head-to-right-wrist transform, same
//   182        loudness, 183 alpha ratio (GeMAPS _sma3, resampleTrack to 10 fps; 0 past
//              the end of the audio or without audio)
// Outputs, 136 values a frame:
//   [0, 68)    per hand, left then right: the 6 proximal joints of kProximalFingers as
//              quaternions (24 values), then the 10 distal joints of kDistalFingers as one
//              angle in radians about the joint's fixed axis (DistalAxes)
//   [68, 136)  their velocities v[t] - v[t-1] (training targets only; zero on frame 0)
// Joints are found by name; the two hands list their fingers in different orders.

namespace twh {

/// Upper-body joints of the inputs: pelvis, spine, neck, head, then per side shoulder,
/// scapula, arm, arm twist, forearm, wrist twist, wrist. Face, fingers, legs, the left-only
/// deltoid helper p_l_delt and body_world are left out.
inline constexpr std::array<const char*, 21> kUpperBodyJoints = {
    "b_root",        "b_spine0",    "b_spine1",        "b_spine2",    "b_spine3",
    "b_neck0",       "b_head",      "b_l_shoulder",    "p_l_scap",    "b_l_arm",
    "b_l_arm_twist", "b_l_forearm", "b_l_wrist_twist", "b_l_wrist",   "b_r_shoulder",
    "p_r_scap",      "b_r_arm",     "b_r_arm_twist",   "b_r_forearm", "b_r_wrist_twist",
    "b_r_wrist"};

/// Finger joints per hand (without the b_l_ / b_r_ prefix), as indices into
/// TwhFingerJoints' order (thumb0..3, index1..3, middle1..3, ring1..3, pinky1..3).
inline constexpr std::array<int, 6> kProximalFingers = {0, 1, 4, 7, 10, 13};
inline constexpr std::array<int, 10> kDistalFingers = {2, 3, 5, 6, 8, 9, 11, 12, 14, 15};

inline constexpr std::size_t kUpperBodyCount = kUpperBodyJoints.size();
inline constexpr std::size_t kFingerJointCount = 32;                   ///< left 16 then right 16
inline constexpr std::size_t kInputDim = kUpperBodyCount * 8 + 14 + 2; // 184
inline constexpr std::size_t kHandValueDim =
    kProximalFingers.size() * 4 + kDistalFingers.size();          // 34
inline constexpr std::size_t kFingerValueDim = 2 * kHandValueDim; // 68
inline constexpr std::size_t kOutputDim = 2 * kFingerValueDim;    // 136
inline constexpr double kModelFps = 10.0;

/// Skeleton indices of the joints the pipeline reads and writes, found by name.
struct SkeletonJoints {
  std::array<int, kUpperBodyCount> upperBody{};
  std::array<int, kFingerJointCount> fingers{}; ///< left 16 then right 16, TwhFingerJoints order
  int head = -1;
  int leftWrist = -1;
  int rightWrist = -1;
};

/// Finds every joint of the layout in `skeleton`; refuses a skeleton that lacks one,
/// naming the first missing joint and `file`.
Result<SkeletonJoints> findSkeletonJoints(const Skeleton& skeleton, const std::string& file);

/// The 32 finger joint names in the order of SkeletonJoints::fingers.
std::vector<std::string> fingerJointNames();
/// Names of the 136 output values ("b_l_thumb0.w", "b_l_index2.angle", "d.b_l_index2.angle"),
/// and of the 184 inputs ("b_root.w", "d.b_root.w", "head>l_wrist.tx", "loudness", ...).
std::vector<std::string> outputNames();
std::vector<std::string> inputNames();

} // namespace twh
