#include "core/motion/JointRoles.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <glm/geometric.hpp>

namespace twh {

namespace {

constexpr double kAdultHeightCm = 172.0;
constexpr double kAdultArmCm = 53.0; ///< shoulder joint to wrist

// ---------------------------------------------------------------------------------------
// Names

/// What a joint's name says, before the chain is consulted.
enum class Tag : std::uint8_t {
  None,
  Helper,
  Twist,
  Face,
  Finger,
  Clavicle,
  Shoulder, ///< the clavicle or the upper arm: the chain decides
  UpperArm,
  Forearm,
  Hand,
  UpperLeg,
  LowerLeg,
  Foot,
  Toe,
  Pelvis,
  Spine,
  Neck,
  Head,
};

struct NameReading {
  std::string base; ///< lower case, without namespace and side marker
  BodySide side = BodySide::Center;
  Tag tag = Tag::None;
  FingerName finger = FingerName::None;
  int fingerDigit = -1; ///< numbered fingers (`Finger0`, `Finger12`): the finger's digit
};

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}
bool endsWith(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
bool has(std::string_view s, std::string_view word) {
  return s.find(word) != std::string_view::npos;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

/// Strips the namespace (`mixamorig:`, `a|b|`) and rig prefixes (`Character1_`, `Bip01 `).
std::string_view stripNamespace(std::string_view name) {
  const std::size_t cut = name.find_last_of(":|");
  if (cut != std::string_view::npos) name.remove_prefix(cut + 1);
  const std::string low = lower(name);
  for (std::string_view rig : {"character", "bip"}) {
    if (!startsWith(low, rig)) continue;
    std::size_t i = rig.size();
    while (i < low.size() && std::isdigit(static_cast<unsigned char>(low[i])))
      ++i;
    if (i < low.size() && (low[i] == '_' || low[i] == ' ') && i > rig.size())
      name.remove_prefix(i + 1);
  }
  return name;
}

NameReading readName(std::string_view fullName) {
  NameReading out;
  const std::string_view original = stripNamespace(fullName);
  std::string s = lower(original);
  auto take = [&](std::size_t from, std::size_t count, BodySide side) {
    s.erase(from, count);
    out.side = side;
  };
  // TWH's b_l_ / p_r_ first, then the families' prefixes and suffixes.
  if (s.size() > 4 && (s[0] == 'b' || s[0] == 'p') && s[1] == '_' && (s[2] == 'l' || s[2] == 'r') &&
      s[3] == '_')
    take(0, 4, s[2] == 'l' ? BodySide::Left : BodySide::Right);
  else if (startsWith(s, "left"))
    take(0, s.size() > 4 && (s[4] == '_' || s[4] == ' ') ? 5 : 4, BodySide::Left);
  else if (startsWith(s, "right"))
    take(0, s.size() > 5 && (s[5] == '_' || s[5] == ' ') ? 6 : 5, BodySide::Right);
  else if (s.size() > 2 && (s[0] == 'l' || s[0] == 'r') && (s[1] == '_' || s[1] == ' '))
    take(0, 2, s[0] == 'l' ? BodySide::Left : BodySide::Right);
  else if (s.size() > 2 && (endsWith(s, ".l") || endsWith(s, "_l") || endsWith(s, " l") ||
                            endsWith(s, ".r") || endsWith(s, "_r") || endsWith(s, " r")))
    take(s.size() - 2, 2, s.back() == 'l' ? BodySide::Left : BodySide::Right);
  else if (original.size() > 2 && (original[0] == 'L' || original[0] == 'R') &&
           std::isupper(static_cast<unsigned char>(original[1])))
    take(0, 1, original[0] == 'L' ? BodySide::Left : BodySide::Right);
  else if (const std::size_t at = s.find("left"); at != std::string::npos)
    take(at, 4, BodySide::Left);
  else if (const std::size_t at = s.find("right"); at != std::string::npos)
    take(at, 5, BodySide::Right);
  out.base = s;

  static constexpr std::pair<const char*, FingerName> kFingers[] = {
      {"thumb", FingerName::Thumb}, {"index", FingerName::Index},  {"middle", FingerName::Middle},
      {"ring", FingerName::Ring},   {"pinky", FingerName::Pinky},  {"little", FingerName::Pinky},
      {"first", FingerName::Thumb}, {"second", FingerName::Index}, {"third", FingerName::Middle},
      {"fourth", FingerName::Ring}, {"fifth", FingerName::Pinky},
  };
  for (const auto& [word, finger] : kFingers)
    if (has(s, word)) {
      out.finger = finger;
      break;
    }
  if (const std::size_t at = s.find("finger"); out.finger == FingerName::None &&
                                               at != std::string::npos && at + 6 < s.size() &&
                                               std::isdigit(static_cast<unsigned char>(s[at + 6])))
    out.fingerDigit = s[at + 6] - '0';

  // Order matters: "hipjoint" before "hip", "forearm" before "arm", twist before its limb.
  if (endsWith(s, "end") || has(s, "nub") || has(s, "null") || has(s, "hipjoint") ||
      has(s, "navel") || has(s, "delt"))
    out.tag = Tag::Helper;
  else if (has(s, "twist") || has(s, "roll"))
    out.tag = Tag::Twist;
  else if (out.finger != FingerName::None || out.fingerDigit >= 0 || has(s, "finger"))
    out.tag = Tag::Finger;
  else if (has(s, "eye") || has(s, "jaw") || has(s, "tongue") || has(s, "teeth") || has(s, "lip") ||
           has(s, "brow") || has(s, "nose") || has(s, "cheek"))
    out.tag = Tag::Face;
  else if (has(s, "collar") || has(s, "clavicle") || has(s, "scap"))
    out.tag = Tag::Clavicle;
  else if (has(s, "shoulder"))
    out.tag = Tag::Shoulder;
  else if (has(s, "forearm") || has(s, "lowerarm") || has(s, "lower_arm") || has(s, "elbow") ||
           s == "farm")
    out.tag = Tag::Forearm;
  else if (has(s, "arm"))
    out.tag = Tag::UpperArm;
  else if (has(s, "wrist") || has(s, "hand"))
    out.tag = Tag::Hand;
  else if (has(s, "upleg") || has(s, "upperleg") || has(s, "upper_leg") || has(s, "thigh") ||
           (has(s, "hip") && out.side != BodySide::Center))
    out.tag = Tag::UpperLeg;
  else if (has(s, "knee") || has(s, "shin") || has(s, "calf") || has(s, "leg"))
    out.tag = Tag::LowerLeg;
  else if (has(s, "ankle") || has(s, "foot"))
    out.tag = Tag::Foot;
  else if (has(s, "toe"))
    out.tag = Tag::Toe;
  else if (has(s, "hip") || has(s, "pelvis") || s == "root" || s == "b_root")
    out.tag = Tag::Pelvis;
  else if (has(s, "spine") || has(s, "chest") || has(s, "back") || has(s, "torso") ||
           has(s, "abdomen") || s == "ab" || s == "l5" || s == "l3" || s == "t12" || s == "t8" ||
           has(s, "waist"))
    out.tag = Tag::Spine;
  else if (has(s, "neck"))
    out.tag = Tag::Neck;
  else if (has(s, "head"))
    out.tag = Tag::Head;
  return out;
}

// ---------------------------------------------------------------------------------------
// The tree and its bind pose

struct Tree {
  const Skeleton& skeleton;
  std::vector<std::vector<int>> children;
  std::vector<glm::dvec3> position; ///< bind-pose world position
  std::vector<double> incoming;     ///< length of the OFFSET into each joint
  std::vector<double> reach;        ///< farthest path distance into the subtree (end sites too)
  std::vector<glm::dvec3> farthest; ///< the point at that distance
  std::vector<int> count;           ///< joints in the subtree, itself included
  std::vector<double> endSite;      ///< longest End Site offset of the joint, -1 without one
  double size = 1.0;                ///< largest extent of the bind pose
  std::vector<NameReading> names;

  explicit Tree(const Skeleton& s) : skeleton(s) {
    const std::size_t n = s.jointCount();
    children.resize(n);
    position.resize(n);
    incoming.resize(n);
    reach.assign(n, 0.0);
    farthest.resize(n);
    count.assign(n, 1);
    endSite.assign(n, -1.0);
    for (std::size_t j = 0; j < n; ++j) {
      const int parent = s.parents[j];
      position[j] = (parent >= 0 ? position[std::size_t(parent)] : glm::dvec3(0.0)) + s.offsets[j];
      incoming[j] = parent >= 0 ? glm::length(s.offsets[j]) : 0.0;
      if (parent >= 0) children[std::size_t(parent)].push_back(int(j));
      farthest[j] = position[j];
      names.push_back(readName(s.names[j]));
    }
    glm::dvec3 low = n ? position[0] : glm::dvec3(0.0), high = low;
    auto extend = [&](const glm::dvec3& p) { low = glm::min(low, p), high = glm::max(high, p); };
    for (const glm::dvec3& p : position)
      extend(p);
    for (const EndSite& e : s.endSites) {
      const auto j = std::size_t(e.parent);
      const double length = glm::length(e.offset);
      endSite[j] = std::max(endSite[j], length);
      extend(position[j] + e.offset);
      if (length > reach[j]) reach[j] = length, farthest[j] = position[j] + e.offset;
    }
    const glm::dvec3 extent = high - low;
    size = std::max({extent.x, extent.y, extent.z, 1e-9});
    for (std::size_t j = n; j-- > 0;) {
      const int parent = s.parents[j];
      if (parent < 0) continue;
      const auto p = std::size_t(parent);
      count[p] += count[j];
      if (incoming[j] + reach[j] > reach[p])
        reach[p] = incoming[j] + reach[j], farthest[p] = farthest[j];
    }
  }

  double branch(int c) const { return incoming[std::size_t(c)] + reach[std::size_t(c)]; }
  bool coincident(int j) const { return incoming[std::size_t(j)] < 0.004 * size; }
  bool leaf(int j) const { return children[std::size_t(j)].empty(); }
  /// A leaf whose End Site has no length: a marker at a chain's end.
  bool tipMarker(int j) const { return leaf(j) && endSite[std::size_t(j)] < 0.004 * size; }
  /// Children whose branch reaches at least `fraction` of the body's size, longest first.
  std::vector<int> branches(int j, double fraction) const {
    std::vector<int> out;
    for (int c : children[std::size_t(j)])
      if (branch(c) >= fraction * size) out.push_back(c);
    std::sort(out.begin(), out.end(), [&](int a, int b) { return branch(a) > branch(b); });
    return out;
  }
  /// The path from j down its longest branches to the end.
  std::vector<int> longestPath(int j) const {
    std::vector<int> path{j};
    while (!leaf(path.back())) {
      const auto& cs = children[std::size_t(path.back())];
      path.push_back(*std::max_element(cs.begin(), cs.end(),
                                       [&](int a, int b) { return branch(a) < branch(b); }));
    }
    return path;
  }
  bool hasFork(int j, double fraction) const {
    if (branches(j, fraction).size() >= 2) return true;
    for (int c : children[std::size_t(j)])
      if (hasFork(c, fraction)) return true;
    return false;
  }
};

constexpr double kMajor = 0.15; ///< a limb or the trunk reaches this fraction of the body

struct Builder {
  const Tree& tree;
  SkeletonRoles& roles;

  JointRoleInfo& at(int j) { return roles.joints[std::size_t(j)]; }
  void set(int j, JointRole role, BodySide side = BodySide::Center) {
    at(j).role = role;
    at(j).side = side;
  }
  /// Marks the whole subtree of j (unless already given a role) as `role`.
  void fill(int j, JointRole role, BodySide side) {
    const BodySide named = tree.names[std::size_t(j)].side;
    if (at(j).role == JointRole::Other) set(j, role, side == BodySide::Center ? named : side);
    for (int c : tree.children[std::size_t(j)])
      fill(c, role, side);
  }
  /// Small branches hanging off a structural joint: markers are helpers, the rest other.
  void sideBranches(int j, const std::vector<int>& keep, BodySide side) {
    for (int c : tree.children[std::size_t(j)]) {
      if (std::find(keep.begin(), keep.end(), c) != keep.end()) continue;
      if (tree.leaf(c) && (tree.tipMarker(c) || tree.names[std::size_t(c)].tag == Tag::Helper))
        set(c, JointRole::Helper, side);
    }
  }
};

glm::dvec3 snapToAxis(glm::dvec3 v) {
  int axis = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[axis])) axis = i;
  glm::dvec3 out(0.0);
  out[axis] = v[axis] >= 0.0 ? 1.0 : -1.0;
  return out;
}

/// Index of the candidate whose value is closest to `target`, or -1 when there is none.
template <class F> int closest(const std::vector<int>& candidates, double target, F value) {
  int best = -1;
  double bestDistance = 0.0;
  for (int c : candidates) {
    const double d = std::abs(value(c) - target);
    if (best < 0 || d < bestDistance) best = c, bestDistance = d;
  }
  return best;
}

/// Path distance from each joint of `path` to the point `end` following the path.
std::vector<double> distancesTo(const Tree& tree, const std::vector<int>& path,
                                const glm::dvec3& end) {
  std::vector<double> out(path.size());
  double d = 0.0;
  glm::dvec3 next = end;
  for (std::size_t i = path.size(); i-- > 0;) {
    d += glm::length(next - tree.position[std::size_t(path[i])]);
    out[i] = d;
    next = tree.position[std::size_t(path[i])];
  }
  return out;
}

/// Roles of the arm joints between the chest and the hand (exclusive), from the names where
/// they read as an arm in order (clavicles, one upper arm, one forearm, twists after the
/// upper arm), else from the limb's proportions.
void classifyArm(Builder& b, const std::vector<int>& path, const glm::dvec3& handAt,
                 BodySide side) {
  const Tree& tree = b.tree;
  // Names: a Shoulder is the clavicle when an upper arm follows, the upper arm after a collar.
  std::vector<JointRole> named;
  bool consistent = !path.empty();
  bool collarSeen = false, upperFollows = false;
  for (int j : path)
    upperFollows = upperFollows || tree.names[std::size_t(j)].tag == Tag::UpperArm;
  int stage = 0; // 0 clavicles, 1 after the upper arm, 2 after the forearm
  for (int j : path) {
    const Tag tag = tree.names[std::size_t(j)].tag;
    JointRole role = JointRole::Other;
    if (tag == Tag::Clavicle)
      role = JointRole::Clavicle, collarSeen = true;
    else if (tag == Tag::Shoulder)
      role = collarSeen || !upperFollows ? JointRole::UpperArm : JointRole::Clavicle;
    else if (tag == Tag::UpperArm)
      role = JointRole::UpperArm;
    else if (tag == Tag::Forearm)
      role = JointRole::Forearm;
    else if (tag == Tag::Twist)
      role = JointRole::Twist;
    else if (tag == Tag::Helper)
      role = JointRole::Helper;
    else
      consistent = false;
    if (role == JointRole::Clavicle && stage != 0) consistent = false;
    if (role == JointRole::UpperArm) consistent = consistent && stage == 0, stage = 1;
    if (role == JointRole::Forearm) consistent = consistent && stage == 1, stage = 2;
    if (role == JointRole::Twist && stage == 0) consistent = false;
    named.push_back(role);
  }
  consistent = consistent && stage == 2;

  // Proportions: the elbow a forearm's length (0.15 of the body) before the hand, the
  // shoulder an upper arm's length (0.165) before the elbow; coincident joints are twists.
  std::vector<JointRole> measured(path.size(), JointRole::Twist);
  const std::vector<double> toHand = distancesTo(tree, path, handAt);
  std::vector<int> candidates;
  for (std::size_t i = 0; i < path.size(); ++i)
    if (i == 0 || !tree.coincident(path[i])) candidates.push_back(int(i));
  std::vector<int> beyondFirst(candidates.begin() + (candidates.size() > 1 ? 1 : 0),
                               candidates.end());
  const int elbow =
      closest(beyondFirst, 0.15 * tree.size, [&](int i) { return toHand[std::size_t(i)]; });
  std::vector<int> beforeElbow;
  for (int i : candidates)
    if (i < elbow) beforeElbow.push_back(i);
  const int shoulder = closest(beforeElbow, 0.165 * tree.size, [&](int i) {
    return toHand[std::size_t(i)] - toHand[std::size_t(elbow)];
  });
  for (std::size_t i = 0; i < path.size(); ++i) {
    const int k = int(i);
    if (k == elbow)
      measured[i] = JointRole::Forearm;
    else if (k == shoulder)
      measured[i] = JointRole::UpperArm;
    else if (shoulder < 0 ? k < elbow : k < shoulder)
      measured[i] = tree.coincident(path[i]) ? JointRole::Helper : JointRole::Clavicle;
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    const JointRole role = consistent ? named[i] : measured[i];
    b.set(path[i], role, side);
    b.at(path[i]).source = role == measured[i] ? RoleSource::Chain : RoleSource::Name;
  }
}

/// Leg joints from the pelvis's child to the end: helpers at the hip, the upper leg, the
/// knee a thigh's length (0.23 of the body) below it, the ankle a shin's length below the
/// knee, then toes; names settle twists and which of two coincident joints is which.
void classifyLeg(Builder& b, const std::vector<int>& path, BodySide side) {
  const Tree& tree = b.tree;
  std::vector<JointRole> named;
  bool consistent = true;
  int stage = 0; // 0 before the upper leg, then 1 upper, 2 lower, 3 foot, 4 toes
  for (int j : path) {
    const Tag tag = tree.names[std::size_t(j)].tag;
    JointRole role = JointRole::Other;
    if (tag == Tag::UpperLeg)
      role = JointRole::UpperLeg, consistent = consistent && stage == 0, stage = 1;
    else if (tag == Tag::LowerLeg)
      role = JointRole::LowerLeg, consistent = consistent && stage == 1, stage = 2;
    else if (tag == Tag::Foot)
      role = JointRole::Foot, consistent = consistent && stage == 2, stage = 3;
    else if (tag == Tag::Toe)
      role = JointRole::Toe, consistent = consistent && stage >= 3, stage = 4;
    else if (tag == Tag::Twist)
      role = JointRole::Twist, consistent = consistent && stage >= 1;
    else if (tag == Tag::Helper)
      role = JointRole::Helper;
    else
      consistent = false;
    named.push_back(role);
  }
  consistent = consistent && stage >= 3;

  std::vector<JointRole> measured(path.size(), JointRole::Other);
  std::size_t i = 0;
  for (; i < path.size() && tree.coincident(path[i]); ++i)
    measured[i] = JointRole::Helper;
  const std::size_t upper = i;
  // The joint after `from` whose path distance from it is nearest `length` (coincident
  // joints skipped), or -1.
  auto nearestAlong = [&](std::size_t from, double length) {
    int best = -1;
    double d = 0.0, bestError = 0.0;
    for (std::size_t k = from + 1; k < path.size(); ++k) {
      d += tree.incoming[std::size_t(path[k])];
      if (tree.coincident(path[k])) continue;
      if (best < 0 || std::abs(d - length) < bestError)
        best = int(k), bestError = std::abs(d - length);
    }
    return best;
  };
  int knee = -1, ankle = -1;
  if (upper < path.size()) {
    measured[upper] = JointRole::UpperLeg;
    knee = nearestAlong(upper, 0.23 * tree.size);
  }
  if (knee >= 0) ankle = nearestAlong(std::size_t(knee), 0.23 * tree.size);
  for (std::size_t k = upper + 1; k < path.size(); ++k) {
    const int at = int(k);
    if (at == knee)
      measured[k] = JointRole::LowerLeg;
    else if (at == ankle)
      measured[k] = JointRole::Foot;
    else if (ankle >= 0 && at > ankle)
      measured[k] = tree.tipMarker(path[k]) ? JointRole::Helper : JointRole::Toe;
    else
      measured[k] = JointRole::Twist;
  }
  for (std::size_t k = 0; k < path.size(); ++k) {
    const JointRole role = consistent ? named[k] : measured[k];
    b.set(path[k], role, side);
    b.at(path[k]).source = role == measured[k] ? RoleSource::Chain : RoleSource::Name;
  }
}

/// The joint of an arm branch that is the hand: the first one 0.15 of the body out with two
/// or more multi-joint child chains, else the first far enough out with two or more
/// children, else the end of the arm (before a tip marker); -1 for an arm that ends in a
/// forearm. `path` gets the arm's joints before the hand.
int findHand(const Tree& tree, int armStart, std::vector<int>& path) {
  path.clear();
  int j = armStart;
  double along = 0.0;
  int fallback = -1;
  std::vector<int> fallbackPath;
  while (true) {
    const auto& cs = tree.children[std::size_t(j)];
    int multi = 0;
    for (int c : cs)
      if (!tree.leaf(c) && tree.branch(c) >= 0.01 * tree.size) ++multi;
    if (along >= 0.15 * tree.size && multi >= 2) return j;
    if (fallback < 0 && along >= 0.25 * tree.size && cs.size() >= 2)
      fallback = j, fallbackPath = path;
    if (cs.empty()) break;
    path.push_back(j);
    j = *std::max_element(cs.begin(), cs.end(),
                          [&](int a, int b) { return tree.branch(a) < tree.branch(b); });
    along += tree.incoming[std::size_t(j)];
  }
  if (fallback >= 0) {
    path = fallbackPath;
    return fallback;
  }
  if (tree.tipMarker(j) && !path.empty()) {
    const int hand = path.back();
    path.pop_back();
    return hand;
  }
  // An End Site longer than a hand ends a forearm: this arm has no hand.
  if (tree.endSite[std::size_t(j)] >= 0.1 * tree.size) {
    path.push_back(j);
    return -1;
  }
  return j;
}

/// Fingers of a hand: each child chain is one finger, segments counted from the hand. The
/// thumb is the chain lying apart from the others, the rest ordered across the palm from
/// the thumb's side; names decide instead where they give every chain a different finger.
void classifyFingers(Builder& b, int hand, BodySide side) {
  const Tree& tree = b.tree;
  std::vector<std::vector<int>> chains;
  for (int c : tree.children[std::size_t(hand)]) {
    if (tree.branch(c) < 0.01 * tree.size) {
      b.set(c, JointRole::Helper, side);
      continue;
    }
    chains.push_back(tree.longestPath(c));
  }
  if (chains.empty()) return;
  const std::size_t n = chains.size();
  std::vector<glm::dvec3> mean(n), base(n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::dvec3 sum(0.0);
    for (int j : chains[i])
      sum += tree.position[std::size_t(j)];
    sum += tree.farthest[std::size_t(chains[i].back())];
    mean[i] = sum / double(chains[i].size() + 1);
    base[i] = tree.position[std::size_t(chains[i].front())];
  }
  // Geometry: the thumb lies farthest from the centroid of the other chains.
  std::vector<FingerName> measured(n, FingerName::None);
  std::size_t thumb = n;
  if (n >= 2) {
    double best = -1.0;
    std::vector<double> apart(n);
    for (std::size_t i = 0; i < n; ++i) {
      glm::dvec3 others(0.0);
      for (std::size_t k = 0; k < n; ++k)
        if (k != i) others += mean[k];
      apart[i] = glm::length(mean[i] - others / double(n - 1));
      if (apart[i] > best) best = apart[i], thumb = i;
    }
    std::vector<double> sorted = apart;
    std::sort(sorted.begin(), sorted.end());
    // With five chains the thumb is always among them; with fewer it must stand out.
    if (n < 5 && sorted.size() >= 2 && best < 1.5 * sorted[sorted.size() - 2]) thumb = n;
  }
  std::vector<std::size_t> rest;
  for (std::size_t i = 0; i < n; ++i)
    if (i != thumb) rest.push_back(i);
  glm::dvec3 centroid(0.0);
  for (std::size_t i : rest)
    centroid += base[i];
  centroid /= double(rest.size());
  const glm::dvec3 handAxis = centroid - tree.position[std::size_t(hand)];
  glm::dvec3 across = thumb < n ? mean[thumb] - centroid : glm::dvec3(0.0);
  if (glm::length(handAxis) > 1e-9)
    across -= glm::normalize(handAxis) * glm::dot(across, glm::normalize(handAxis));
  std::sort(rest.begin(), rest.end(), [&](std::size_t a, std::size_t c) {
    return glm::dot(base[a] - centroid, across) > glm::dot(base[c] - centroid, across);
  });
  if (thumb < n) measured[thumb] = FingerName::Thumb;
  for (std::size_t k = 0; k < rest.size() && k < 4; ++k)
    measured[rest[k]] = FingerName(int(FingerName::Index) + int(k));

  // Names: each chain's finger by its joints' names (numbered fingers from the lowest digit).
  std::vector<FingerName> named(n, FingerName::None);
  int lowestDigit = 10;
  for (const auto& chain : chains)
    for (int j : chain)
      if (tree.names[std::size_t(j)].fingerDigit >= 0)
        lowestDigit = std::min(lowestDigit, tree.names[std::size_t(j)].fingerDigit);
  for (std::size_t i = 0; i < n; ++i)
    for (int j : chains[i]) {
      const NameReading& r = tree.names[std::size_t(j)];
      if (r.finger != FingerName::None)
        named[i] = r.finger;
      else if (r.fingerDigit >= 0 && r.fingerDigit - lowestDigit < 5)
        named[i] = FingerName(int(FingerName::Thumb) + r.fingerDigit - lowestDigit);
      if (named[i] != FingerName::None) break;
    }
  std::vector<FingerName> distinct = named;
  std::sort(distinct.begin(), distinct.end());
  const bool namesDecide = std::find(named.begin(), named.end(), FingerName::None) == named.end() &&
                           std::adjacent_find(distinct.begin(), distinct.end()) == distinct.end();
  for (std::size_t i = 0; i < n; ++i) {
    const FingerName finger = namesDecide ? named[i] : measured[i];
    for (std::size_t s = 0; s < chains[i].size(); ++s) {
      const int j = chains[i][s];
      const bool tip = s > 0 && s + 1 == chains[i].size() && tree.tipMarker(j);
      if (tip || finger == FingerName::None || s >= 4) {
        b.set(j, tip ? JointRole::Helper : JointRole::Other, side);
        continue;
      }
      b.set(j, JointRole::Finger, side);
      b.at(j).finger = finger;
      b.at(j).segment = std::uint8_t(s + 1);
      b.at(j).source = finger == measured[i] ? RoleSource::Chain : RoleSource::Name;
    }
    // Side branches inside a finger (rare) keep their default role.
  }
}

/// Which of a pair of limbs is the left one: by name where the two names say left and
/// right, else by the body's left direction.
std::array<BodySide, 2> limbSides(const Tree& tree, int a, int c, const glm::dvec3& origin,
                                  const glm::dvec3& left) {
  const BodySide na = tree.names[std::size_t(a)].side, nc = tree.names[std::size_t(c)].side;
  if (na != BodySide::Center && nc != BodySide::Center && na != nc) return {na, nc};
  const double da = glm::dot(tree.farthest[std::size_t(a)] - origin, left);
  const double dc = glm::dot(tree.farthest[std::size_t(c)] - origin, left);
  return da >= dc ? std::array{BodySide::Left, BodySide::Right}
                  : std::array{BodySide::Right, BodySide::Left};
}

/// The pair of branches most alike (reach and joint count): the two arms or the two legs.
std::pair<int, int> mostAlikePair(const Tree& tree, const std::vector<int>& branches) {
  std::pair<int, int> best{-1, -1};
  double bestScore = 1e300;
  for (std::size_t i = 0; i < branches.size(); ++i)
    for (std::size_t k = i + 1; k < branches.size(); ++k) {
      const int a = branches[i], c = branches[k];
      const double reach =
          std::abs(tree.branch(a) - tree.branch(c)) / std::max(tree.branch(a), tree.branch(c));
      const double count = std::abs(tree.count[std::size_t(a)] - tree.count[std::size_t(c)]) /
                           double(std::max(tree.count[std::size_t(a)], tree.count[std::size_t(c)]));
      if (reach + 0.5 * count < bestScore) bestScore = reach + 0.5 * count, best = {a, c};
    }
  return best;
}

} // namespace

// ---------------------------------------------------------------------------------------

std::string_view roleName(JointRole role) {
  static constexpr std::string_view kNames[] = {
      "other",     "pelvis",    "spine",   "neck",  "head",   "face",
      "clavicle",  "upper_arm", "forearm", "hand",  "finger", "upper_leg",
      "lower_leg", "foot",      "toe",     "twist", "helper"};
  return kNames[std::size_t(role)];
}
std::string_view sideName(BodySide side) {
  static constexpr std::string_view kNames[] = {"center", "left", "right"};
  return kNames[std::size_t(side)];
}
std::string_view fingerName(FingerName finger) {
  static constexpr std::string_view kNames[] = {"", "thumb", "index", "middle", "ring", "pinky"};
  return kNames[std::size_t(finger)];
}
std::string_view sourceName(RoleSource source) {
  static constexpr std::string_view kNames[] = {"chain", "name", "file"};
  return kNames[std::size_t(source)];
}
std::optional<JointRole> parseRole(std::string_view text) {
  for (int r = 0; r <= int(JointRole::Helper); ++r)
    if (roleName(JointRole(r)) == text) return JointRole(r);
  return std::nullopt;
}
std::optional<BodySide> parseSide(std::string_view text) {
  for (int s = 0; s <= int(BodySide::Right); ++s)
    if (sideName(BodySide(s)) == text) return BodySide(s);
  return std::nullopt;
}
std::optional<FingerName> parseFinger(std::string_view text) {
  for (int f = 1; f <= int(FingerName::Pinky); ++f)
    if (fingerName(FingerName(f)) == text) return FingerName(f);
  return std::nullopt;
}

SkeletonRoles inferJointRoles(const Skeleton& skeleton) {
  SkeletonRoles roles;
  roles.joints.resize(skeleton.jointCount());
  if (skeleton.jointCount() == 0) return roles;
  const Tree tree(skeleton);
  Builder b{tree, roles};

  // The trunk from the root down single long branches to the first fork.
  int root = 0;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    if (skeleton.parents[j] < 0 && tree.count[j] > tree.count[std::size_t(root)]) root = int(j);
  std::vector<int> above;
  int fork = root;
  std::vector<int> forkBranches = tree.branches(fork, kMajor);
  while (forkBranches.size() == 1) {
    above.push_back(fork);
    fork = forkBranches.front();
    forkBranches = tree.branches(fork, kMajor);
  }
  if (forkBranches.empty()) {
    roles.index(skeleton);
    return roles;
  }
  // The fork is the pelvis when exactly one branch forks again (the spine, into the arms);
  // otherwise it is the chest of a body without legs.
  std::vector<int> forking;
  for (int c : forkBranches)
    if (tree.hasFork(c, kMajor)) forking.push_back(c);
  // Where the chain cannot tell legs from arms, the file's Y axis (up almost everywhere) does.
  auto pointsDown = [&](int c) {
    const glm::dvec3 d = tree.farthest[std::size_t(c)] - tree.position[std::size_t(fork)];
    return d.y < -0.5 * glm::length(d);
  };
  int pelvis = -1, chest = -1;
  std::vector<int> legs;
  std::vector<int> spine;
  if (!forking.empty()) {
    pelvis = fork;
    const int spineStart = *std::max_element(forking.begin(), forking.end(), [&](int a, int c) {
      return tree.count[std::size_t(a)] < tree.count[std::size_t(c)];
    });
    for (int c : forkBranches)
      if (c != spineStart) legs.push_back(c);
    for (int j = spineStart;;) {
      const std::vector<int> next = tree.branches(j, kMajor);
      spine.push_back(j);
      if (next.size() != 1) {
        chest = next.size() >= 2 ? j : -1;
        break;
      }
      j = next.front();
    }
  } else if (std::any_of(forkBranches.begin(), forkBranches.end(),
                         [&](int c) { return pointsDown(c); })) {
    // No branch forks again and some hang down: a pelvis whose spine carries no arms.
    pelvis = fork;
    int spineStart = -1;
    for (int c : forkBranches)
      if (pointsDown(c))
        legs.push_back(c);
      else if (spineStart < 0)
        spineStart = c;
    for (int j = spineStart; j >= 0;) {
      spine.push_back(j);
      const std::vector<int> next = tree.branches(j, kMajor);
      j = next.size() == 1 ? next.front() : -1;
    }
  } else {
    chest = fork;
    pelvis = above.empty() ? fork : above.front();
    for (std::size_t i = 1; i < above.size(); ++i)
      spine.push_back(above[i]);
    if (chest != pelvis) spine.push_back(chest);
    above.clear();
  }
  for (int j : above)
    b.set(j, JointRole::Other);
  b.set(pelvis, JointRole::Pelvis);
  for (int j : spine)
    b.set(j, JointRole::Spine);

  // Up: from the feet to the pelvis, else from the pelvis to the chest.
  glm::dvec3 up(0.0, 1.0, 0.0);
  if (legs.size() >= 1) {
    glm::dvec3 low(0.0);
    for (int leg : legs)
      low += tree.farthest[std::size_t(leg)];
    up = tree.position[std::size_t(pelvis)] - low / double(legs.size());
  } else if (chest >= 0 && chest != pelvis) {
    up = tree.position[std::size_t(chest)] - tree.position[std::size_t(pelvis)];
  }
  roles.up = glm::length(up) > 1e-9 ? snapToAxis(up) : glm::dvec3(0.0, 1.0, 0.0);

  // The chest's branches: the neck is the one pointing up, the arms the two most alike.
  int neck = -1;
  std::vector<int> arms;
  if (chest >= 0) {
    std::vector<int> candidates = tree.branches(chest, 0.04);
    double bestUp = -2.0;
    for (int c : candidates) {
      const glm::dvec3 d = tree.farthest[std::size_t(c)] - tree.position[std::size_t(chest)];
      const double along = glm::length(d) > 1e-9 ? glm::dot(glm::normalize(d), roles.up) : -1.0;
      if (along > bestUp) bestUp = along, neck = c;
    }
    // A body without a head has no branch pointing up: its arms are not a neck.
    if (bestUp < 0.5) neck = -1;
    std::vector<int> others;
    for (int c : candidates)
      if (c != neck && tree.branch(c) >= kMajor * tree.size) others.push_back(c);
    if (others.size() >= 2) {
      auto [a, c] = mostAlikePair(tree, others);
      arms = {a, c};
    } else {
      arms = others;
    }
  }
  std::vector<int> trunkKeep(spine.begin(), spine.end());

  // Neck and head: down the neck's longest path; the head is the first joint with two or more
  // children, or the last before a tip marker.
  int headJoint = -1;
  if (neck >= 0) {
    const std::vector<int> path = tree.longestPath(neck);
    std::size_t headAt = path.size() - 1;
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (tree.children[std::size_t(path[i])].size() >= 2) {
        headAt = i;
        break;
      }
      if (i + 1 < path.size() && tree.tipMarker(path[i + 1]) && i + 2 == path.size()) {
        headAt = i;
        break;
      }
    }
    const std::size_t neckJoints = headAt;
    for (std::size_t i = 0; i < path.size(); ++i) {
      if (i < neckJoints)
        b.set(path[i], JointRole::Neck);
      else if (i == headAt)
        b.set(path[i], JointRole::Head);
    }
    const int head = path[headAt];
    headJoint = head;
    for (int c : tree.children[std::size_t(head)]) {
      if (tree.tipMarker(c) || (tree.leaf(c) && tree.names[std::size_t(c)].tag == Tag::Helper)) {
        b.set(c, JointRole::Helper);
        continue;
      }
      if (headAt + 1 < path.size() && c == path[headAt + 1] &&
          tree.names[std::size_t(c)].tag == Tag::Head) {
        b.set(c, JointRole::Helper);
        continue;
      }
      b.fill(c, JointRole::Face, BodySide::Center);
    }
    for (std::size_t i = 0; i < headAt; ++i)
      b.sideBranches(path[i], {path[i + 1]}, BodySide::Center);
  }
  for (std::size_t i = 0; i < spine.size(); ++i)
    b.sideBranches(spine[i], {i + 1 < spine.size() ? spine[i + 1] : neck}, BodySide::Center);

  // Forward: along the feet, else toward the face, else +Z; left = up x forward.
  auto horizontal = [&](glm::dvec3 v) { return v - roles.up * glm::dot(v, roles.up); };
  glm::dvec3 forward(0.0);
  for (int leg : legs) {
    const std::vector<int> path = tree.longestPath(leg);
    const glm::dvec3 toe = tree.farthest[std::size_t(path.back())];
    // The foot's direction: from the last joint at the leg's bottom height to the toe tip.
    forward +=
        horizontal(toe - tree.position[std::size_t(path[path.size() > 1 ? path.size() - 2 : 0])]);
  }
  if (glm::length(forward) < 0.01 * tree.size && headJoint >= 0) {
    for (int c : tree.children[std::size_t(headJoint)])
      if (roles.joints[std::size_t(c)].role == JointRole::Face)
        forward +=
            horizontal(tree.position[std::size_t(c)] - tree.position[std::size_t(headJoint)]);
  }
  if (glm::length(forward) < 0.01 * tree.size) {
    forward = horizontal(glm::dvec3(0.0, 0.0, 1.0));
    if (glm::length(forward) < 1e-9) forward = horizontal(glm::dvec3(0.0, -1.0, 0.0));
  }
  roles.forward = glm::normalize(forward);
  const glm::dvec3 left = glm::cross(roles.up, roles.forward);

  // Arms.
  const glm::dvec3 chestAt = chest >= 0 ? tree.position[std::size_t(chest)] : glm::dvec3(0.0);
  std::array<BodySide, 2> armSides{BodySide::Left, BodySide::Right};
  if (arms.size() == 2)
    armSides = limbSides(tree, arms[0], arms[1], chestAt, left);
  else if (arms.size() == 1) {
    const BodySide named = tree.names[std::size_t(arms[0])].side;
    armSides[0] = named != BodySide::Center ? named
                  : glm::dot(tree.farthest[std::size_t(arms[0])] - chestAt, left) >= 0.0
                      ? BodySide::Left
                      : BodySide::Right;
  }
  for (std::size_t a = 0; a < arms.size(); ++a) {
    std::vector<int> path;
    const int hand = findHand(tree, arms[a], path);
    const BodySide side = armSides[a];
    classifyArm(b, path,
                hand >= 0 ? tree.position[std::size_t(hand)]
                          : tree.farthest[std::size_t(path.back())],
                side);
    for (std::size_t i = 0; i < path.size(); ++i)
      b.sideBranches(path[i], {i + 1 < path.size() ? path[i + 1] : hand}, side);
    if (hand >= 0) {
      b.set(hand, JointRole::Hand, side);
      classifyFingers(b, hand, side);
    }
    trunkKeep.push_back(arms[a]);
  }
  if (chest >= 0) b.sideBranches(chest, trunkKeep, BodySide::Center);

  // Legs: the pair most alike among the pelvis's other long branches.
  if (legs.size() > 2) {
    auto [l, r] = mostAlikePair(tree, legs);
    legs = {l, r};
  }
  const glm::dvec3 pelvisAt = tree.position[std::size_t(pelvis)];
  std::array<BodySide, 2> legSides{BodySide::Left, BodySide::Right};
  if (legs.size() == 2)
    legSides = limbSides(tree, legs[0], legs[1], pelvisAt, left);
  else if (legs.size() == 1)
    legSides[0] = glm::dot(tree.farthest[std::size_t(legs[0])] - pelvisAt, left) >= 0.0
                      ? BodySide::Left
                      : BodySide::Right;
  for (std::size_t l = 0; l < legs.size(); ++l)
    classifyLeg(b, tree.longestPath(legs[l]), legSides[l]);
  b.sideBranches(pelvis, {}, BodySide::Center);

  // Size along the up axis, as tall as an adult.
  double low = 1e300, high = -1e300;
  for (const glm::dvec3& p : tree.position)
    low = std::min(low, glm::dot(p, roles.up)), high = std::max(high, glm::dot(p, roles.up));
  for (const EndSite& e : skeleton.endSites) {
    const double h = glm::dot(tree.position[std::size_t(e.parent)] + e.offset, roles.up);
    low = std::min(low, h), high = std::max(high, h);
  }
  roles.unitPerCm = std::max(high - low, 1e-9) / kAdultHeightCm;
  roles.index(skeleton);
  // Without feet or a head the height is not a person's: measure an arm instead, from the
  // shoulder joint to the wrist (53 cm on an adult of 172).
  const bool wholeBody =
      roles.head >= 0 && (!roles.feet[kLeft].empty() || !roles.feet[kRight].empty());
  for (std::size_t s = 0; s < 2 && !wholeBody; ++s) {
    const auto& chain = roles.armChains[s];
    const auto upper = std::find_if(chain.begin(), chain.end(), [&](int j) {
      return roles.joints[std::size_t(j)].role == JointRole::UpperArm;
    });
    if (upper == chain.end() || roles.hands[s] < 0) continue;
    double arm = 0.0;
    for (auto it = upper + 1; it != chain.end(); ++it)
      arm += tree.incoming[std::size_t(*it)];
    if (arm > 0.0) {
      roles.unitPerCm = arm / kAdultArmCm;
      break;
    }
  }
  return roles;
}

void SkeletonRoles::index(const Skeleton& skeleton) {
  pelvis = head = -1;
  hands = {-1, -1};
  spineChain.clear();
  for (auto& chain : armChains)
    chain.clear();
  for (auto& hand : fingers)
    hand.clear();
  for (auto& foot : feet)
    foot.clear();
  auto sideIndex = [](BodySide s) { return s == BodySide::Left ? kLeft : kRight; };
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointRoleInfo& info = joints[j];
    if (info.role == JointRole::Pelvis && pelvis < 0) pelvis = int(j);
    if (info.role == JointRole::Head && head < 0) head = int(j);
    if (info.side == BodySide::Center) continue;
    const std::size_t s = sideIndex(info.side);
    if (info.role == JointRole::Hand && hands[s] < 0) hands[s] = int(j);
    if (info.role == JointRole::Foot || info.role == JointRole::Toe) feet[s].push_back(int(j));
  }
  auto role = [&](int j) { return joints[std::size_t(j)].role; };
  // The spine chain: from the head (or the last spine or neck joint) down to the pelvis.
  int top = head;
  if (top < 0)
    for (std::size_t j = 0; j < joints.size(); ++j)
      if (role(int(j)) == JointRole::Spine || role(int(j)) == JointRole::Neck) top = int(j);
  for (int j = top; j >= 0; j = skeleton.parents[std::size_t(j)]) {
    const JointRole r = role(j);
    if (r == JointRole::Pelvis || r == JointRole::Spine || r == JointRole::Neck ||
        r == JointRole::Head)
      spineChain.push_back(j);
    if (j == pelvis) break;
  }
  std::reverse(spineChain.begin(), spineChain.end());
  // Arm chains: up from each hand while the joints are arm joints.
  for (std::size_t s = 0; s < 2; ++s) {
    for (int j = hands[s]; j >= 0; j = skeleton.parents[std::size_t(j)]) {
      const JointRole r = role(j);
      if (j != hands[s] && r != JointRole::Clavicle && r != JointRole::UpperArm &&
          r != JointRole::Forearm && r != JointRole::Twist && r != JointRole::Helper)
        break;
      armChains[s].push_back(j);
    }
    std::reverse(armChains[s].begin(), armChains[s].end());
    // Fingers: grouped by finger, thumb first, each ordered by segment.
    for (int f = int(FingerName::Thumb); f <= int(FingerName::Pinky); ++f) {
      std::vector<int> chain;
      for (std::size_t j = 0; j < joints.size(); ++j)
        if (joints[j].role == JointRole::Finger && sideIndex(joints[j].side) == s &&
            joints[j].side != BodySide::Center && joints[j].finger == FingerName(f))
          chain.push_back(int(j));
      std::sort(chain.begin(), chain.end(), [&](int a, int c) {
        return joints[std::size_t(a)].segment < joints[std::size_t(c)].segment;
      });
      if (!chain.empty()) fingers[s].push_back(chain);
    }
  }
}

std::size_t SkeletonRoles::fingerJointCount(std::size_t side) const {
  std::size_t n = 0;
  for (const auto& chain : fingers[side])
    n += chain.size();
  return n;
}

std::vector<int> SkeletonRoles::fingerJoints() const {
  std::vector<int> out;
  for (const auto& hand : fingers)
    for (const auto& chain : hand)
      out.insert(out.end(), chain.begin(), chain.end());
  return out;
}

std::vector<std::string> SkeletonRoles::missingParts() const {
  std::vector<std::string> out;
  if (pelvis < 0) out.push_back("pelvis");
  if (head < 0) out.push_back("head");
  for (std::size_t s : {kLeft, kRight}) {
    const std::string side = s == kLeft ? "left " : "right ";
    if (hands[s] < 0)
      out.push_back(side + "hand");
    else if (fingers[s].empty())
      out.push_back(side + "fingers");
    if (feet[s].empty()) out.push_back(side + "foot");
  }
  return out;
}

double bindFloor(const Skeleton& skeleton, const glm::dvec3& up) {
  std::vector<glm::dvec3> position(skeleton.jointCount());
  double low = 1e300;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const int parent = skeleton.parents[j];
    position[j] =
        (parent >= 0 ? position[std::size_t(parent)] : glm::dvec3(0.0)) + skeleton.offsets[j];
    low = std::min(low, glm::dot(position[j], up));
  }
  for (const EndSite& e : skeleton.endSites)
    low = std::min(low, glm::dot(position[std::size_t(e.parent)] + e.offset, up));
  return low == 1e300 ? 0.0 : low;
}

} // namespace twh
