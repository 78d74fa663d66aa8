#include "core/motion/Skeleton.h"

#include <unordered_set>

namespace twh {

std::string_view channelName(ChannelType type) {
  switch (type) {
  case ChannelType::Xposition:
    return "Xposition";
  case ChannelType::Yposition:
    return "Yposition";
  case ChannelType::Zposition:
    return "Zposition";
  case ChannelType::Xrotation:
    return "Xrotation";
  case ChannelType::Yrotation:
    return "Yrotation";
  case ChannelType::Zrotation:
    return "Zrotation";
  }
  return "?";
}

bool isRotation(ChannelType type) {
  return type >= ChannelType::Xrotation;
}

int channelAxis(ChannelType type) {
  return int(type) % 3;
}

int Skeleton::find(std::string_view name) const {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (names[j] == name) return int(j);
  return -1;
}

std::vector<int> Skeleton::children(int joint) const {
  std::vector<int> out;
  for (std::size_t j = 0; j < parents.size(); ++j)
    if (parents[j] == joint) out.push_back(int(j));
  return out;
}

std::optional<std::string> Skeleton::validate() {
  const std::size_t n = names.size();
  if (n == 0) return "the skeleton has no joints";
  if (parents.size() != n || offsets.size() != n || channels.size() != n)
    return "the skeleton's joint arrays differ in length";
  std::unordered_set<std::string_view> seen;
  sampling.assign(n, JointSampling{});
  std::uint32_t next = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const std::string& name = names[j];
    if (!seen.insert(name).second) return "joint name '" + name + "' is used twice";
    if (parents[j] >= std::int32_t(j) || parents[j] < -1)
      return "joint '" + name + "' comes before its parent";
    const JointChannels& ch = channels[j];
    if (ch.count > 6) return "joint '" + name + "' has more than 6 channels";
    if (ch.first != next) return "joint '" + name + "' channels are not consecutive";
    JointSampling& s = sampling[j];
    bool used[6] = {};
    for (std::uint8_t c = 0; c < ch.count; ++c) {
      const ChannelType type = ch.types[c];
      if (used[int(type)])
        return "joint '" + name + "' lists " + std::string(channelName(type)) + " twice";
      used[int(type)] = true;
      const std::int32_t index = std::int32_t(ch.first + c);
      if (isRotation(type)) {
        s.rotationIndex[s.rotationCount] = index;
        s.rotationAxis[s.rotationCount] = std::uint8_t(channelAxis(type));
        ++s.rotationCount;
      } else {
        s.position[channelAxis(type)] = index;
      }
    }
    next += ch.count;
  }
  for (const EndSite& site : endSites)
    if (site.parent < 0 || std::size_t(site.parent) >= n) return "an End Site has no joint";
  channelCount = next;
  return std::nullopt;
}

} // namespace twh
