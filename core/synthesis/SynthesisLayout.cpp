#include "core/synthesis/SynthesisLayout.h"

#include "core/motion/BvhReader.h"
#include "core/takes/TwhHierarchy.h"

#include <fstream>

namespace twh {

std::string describeRole(JointRole role, BodySide side) {
  std::string what(roleName(role));
  if (role == JointRole::Finger) what = "fingers";
  for (char& c : what)
    if (c == '_') c = ' ';
  if (side == BodySide::Center) return what + " (role " + std::string(roleName(role)) + ")";
  const std::string sideText(sideName(side));
  return (role == JointRole::Finger ? "fingers on the " + sideText + " hand"
                                    : sideText + " " + what) +
         " (role " + std::string(roleName(role)) + ", side " + sideText + ")";
}

std::vector<std::string> SynthesisLayout::outputNames() const {
  std::vector<std::string> names;
  for (std::size_t hand = 0; hand < 2; ++hand) {
    for (std::size_t k : proximal[hand])
      for (const char* c : {".w", ".x", ".y", ".z"})
        names.push_back(fingerNames[k] + c);
    for (std::size_t k : distal[hand])
      names.push_back(fingerNames[k] + ".angle");
  }
  for (std::size_t i = 0, values = names.size(); i < values; ++i)
    names.push_back("d." + names[i]);
  return names;
}

std::vector<std::string> SynthesisLayout::inputNames() const {
  std::vector<std::string> names;
  for (const std::string& joint : upperBodyNames)
    for (const char* c : {".w", ".x", ".y", ".z"})
      names.push_back(joint + c);
  for (std::size_t i = 0, values = names.size(); i < values; ++i)
    names.push_back("d." + names[i]);
  for (const char* side : {"head>l_wrist", "head>r_wrist"})
    for (const char* c : {".tx", ".ty", ".tz", ".qw", ".qx", ".qy", ".qz"})
      names.push_back(std::string(side) + c);
  names.push_back("loudness");
  names.push_back("alpha_ratio");
  return names;
}

std::vector<std::string> SynthesisLayout::distalNames() const {
  std::vector<std::string> names;
  for (const auto& hand : distal)
    for (std::size_t k : hand)
      names.push_back(fingerNames[k]);
  return names;
}

bool SynthesisLayout::sameJoints(const SynthesisLayout& other) const {
  return upperBodyNames == other.upperBodyNames && fingerNames == other.fingerNames &&
         proximal == other.proximal && distal == other.distal;
}

std::uint64_t SynthesisLayout::fingerprint() const {
  std::uint64_t hash = 1469598103934665603ull; // FNV-1a 64
  for (const auto& names : {inputNames(), outputNames()})
    for (const std::string& name : names)
      for (const char c : name + '\n')
        hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return hash;
}

Result<SynthesisLayout> makeSynthesisLayout(const Skeleton& skeleton, SkeletonRoles roles,
                                            const std::string& file) {
  const auto refuse = [&](JointRole role, BodySide side) {
    return Error{file, 0,
                 "the skeleton has no " + describeRole(role, side) +
                     ", which finger synthesis needs"};
  };
  if (roles.pelvis < 0) return refuse(JointRole::Pelvis, BodySide::Center);
  if (roles.head < 0) return refuse(JointRole::Head, BodySide::Center);
  for (std::size_t side : {kLeft, kRight}) {
    const BodySide named = side == kLeft ? BodySide::Left : BodySide::Right;
    if (roles.hands[side] < 0) return refuse(JointRole::Hand, named);
    if (roles.fingers[side].empty()) return refuse(JointRole::Finger, named);
  }
  SynthesisLayout out;
  out.upperBody = roles.spineChain;
  for (const auto& arm : roles.armChains)
    out.upperBody.insert(out.upperBody.end(), arm.begin(), arm.end());
  out.fingers = roles.fingerJoints();
  out.head = roles.head;
  out.wrists = roles.hands;
  std::size_t first = 0;
  for (std::size_t hand : {kLeft, kRight})
    for (const std::vector<int>& finger : roles.fingers[hand]) {
      out.chains.push_back({hand, first, finger.size()});
      // The last two joints of a finger bend about one axis; those nearer the hand do not.
      for (std::size_t k = 0; k < finger.size(); ++k)
        (k + 2 < finger.size() ? out.proximal : out.distal)[hand].push_back(first + k);
      first += finger.size();
    }
  for (int j : out.upperBody)
    out.upperBodyNames.push_back(skeleton.names[std::size_t(j)]);
  for (int j : out.fingers)
    out.fingerNames.push_back(skeleton.names[std::size_t(j)]);
  out.roles = std::move(roles);
  return out;
}

Result<SynthesisLayout> loadSynthesisLayout(const Skeleton& skeleton, const std::string& bvhPath) {
  auto roles = loadJointRoles(skeleton, bvhPath);
  if (!roles) return roles.error();
  return makeSynthesisLayout(skeleton, std::move(*roles), bvhPath);
}

bool sameSkeleton(const SynthesisSkeleton& a, const SynthesisSkeleton& b) {
  const Skeleton &x = a.skeleton, &y = b.skeleton;
  if (x.names != y.names || x.parents != y.parents || x.offsets != y.offsets ||
      x.endSites.size() != y.endSites.size())
    return false;
  for (std::size_t e = 0; e < x.endSites.size(); ++e)
    if (x.endSites[e].parent != y.endSites[e].parent ||
        x.endSites[e].offset != y.endSites[e].offset)
      return false;
  const auto& r = a.layout.roles.joints;
  const auto& s = b.layout.roles.joints;
  if (r.size() != s.size()) return false;
  for (std::size_t j = 0; j < r.size(); ++j)
    if (r[j].role != s[j].role || r[j].side != s[j].side || r[j].finger != s[j].finger ||
        r[j].segment != s[j].segment)
      return false;
  return true;
}

Result<SynthesisSkeleton> readSynthesisSkeleton(const std::filesystem::path& bvh) {
  std::ifstream in(bvh, std::ios::binary);
  if (!in) return Error{bvh.string(), 0, "cannot open the take"};
  std::string hierarchy, line;
  while (std::getline(in, line) && !line.starts_with("MOTION"))
    hierarchy += line + '\n';
  auto skeleton = parseBvhHierarchy(hierarchy, bvh.string());
  if (!skeleton) return skeleton.error();
  auto layout = loadSynthesisLayout(*skeleton, bvh.string());
  if (!layout) return layout.error();
  return SynthesisSkeleton{std::move(*skeleton), std::move(*layout)};
}

const SynthesisSkeleton& twhSynthesisSkeleton() {
  static const SynthesisSkeleton twh = [] {
    auto skeleton = parseBvhHierarchy(twhHierarchyText(), "twh-skeleton-hierarchy.bvh");
    auto layout = makeSynthesisLayout(*skeleton, inferJointRoles(*skeleton), "twh skeleton");
    return SynthesisSkeleton{std::move(*skeleton), std::move(*layout)};
  }();
  return twh;
}

} // namespace twh
