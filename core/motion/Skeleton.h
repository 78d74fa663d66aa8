#pragma once

#include "core/Error.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twh {

/// One channel of a BVH joint, in the order the file lists them.
enum class ChannelType : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

/// "Xrotation" and the like, as BVH spells them.
std::string_view channelName(ChannelType type);
bool isRotation(ChannelType type);
/// 0, 1, 2 for X, Y, Z.
int channelAxis(ChannelType type);

/// Where a joint's values sit in a motion frame and what they mean.
struct JointChannels {
  std::uint32_t first = 0; ///< index of the joint's first value in a frame
  std::uint8_t count = 0;  ///< 0 to 6
  std::array<ChannelType, 6> types{};
};

/// Precomputed per-joint sampling layout, so that sampling needs no branching on names:
/// position[i] is the frame index of the X/Y/Z position channel or -1 (then the OFFSET
/// component is used); rotation lists the rotation channels in file order, applied as
/// R = R(rotation[0]) * R(rotation[1]) * ... (the BVH convention).
struct JointSampling {
  std::array<std::int32_t, 3> position{-1, -1, -1};
  std::array<std::int32_t, 3> rotationIndex{-1, -1, -1};
  std::array<std::uint8_t, 3> rotationAxis{0, 0, 0};
  std::uint8_t rotationCount = 0;
};

/// A terminal point of a chain (BVH "End Site"): a fingertip, the top of the head.
struct EndSite {
  std::int32_t parent = -1;
  glm::dvec3 offset{0.0};
};

/// A validated joint hierarchy. Joints are in topological order (a parent comes before its
/// children, parents[j] < j, roots have -1), as BVH lists them. Values are immutable
/// after validate(); construct with SkeletonBuilder-like code (the BVH reader, the demo
/// generator) and call validate() once.
struct Skeleton {
  std::vector<std::string> names;
  std::vector<std::int32_t> parents;
  std::vector<glm::dvec3> offsets;
  std::vector<JointChannels> channels;
  std::vector<EndSite> endSites;

  /// Filled by validate().
  std::vector<JointSampling> sampling;
  std::uint32_t channelCount = 0;

  std::size_t jointCount() const { return names.size(); }
  /// Index of the joint with exactly this name, or -1.
  int find(std::string_view name) const;
  /// Children of joint j, in order.
  std::vector<int> children(int joint) const;

  /// Checks topological order, unique names, channel layout (no repeated channel type,
  /// consecutive first indices) and fills sampling and channelCount. The error names the
  /// joint at fault.
  std::optional<std::string> validate();
};

} // namespace twh
