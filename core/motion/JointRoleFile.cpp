// Roles files (overrides beside a take or given with --roles) and the ground from the motion.

#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

namespace twh {

namespace {

using Json = nlohmann::json;

std::size_t lineAt(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + std::size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n'));
}

/// The line of each object directly inside the top object's arrays ("joints": [{...}, ...]),
/// in order: nlohmann keeps no positions, so a small scanner finds them.
std::vector<std::size_t> entryLines(std::string_view text) {
  std::vector<std::size_t> lines;
  int depth = 0;
  bool inString = false, escaped = false;
  std::size_t line = 1;
  for (char c : text) {
    if (c == '\n') ++line;
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      continue;
    }
    if (c == '"')
      inString = true;
    else if (c == '{' || c == '[') {
      if (c == '{' && depth == 2) lines.push_back(line);
      ++depth;
    } else if (c == '}' || c == ']')
      --depth;
  }
  return lines;
}

bool uniqueRole(JointRole role) {
  switch (role) {
  case JointRole::Pelvis:
  case JointRole::Head:
  case JointRole::Hand:
  case JointRole::UpperArm:
  case JointRole::Forearm:
  case JointRole::UpperLeg:
  case JointRole::LowerLeg:
  case JointRole::Foot:
  case JointRole::Finger:
    return true;
  default:
    return false;
  }
}

/// What may be held by one joint only: the role, its side (for limbs) and finger segment.
std::tuple<JointRole, BodySide, FingerName, int> uniqueKey(const JointRoleInfo& info) {
  const bool centred = info.role == JointRole::Pelvis || info.role == JointRole::Head;
  return {info.role, centred ? BodySide::Center : info.side, info.finger, info.segment};
}

std::string describe(const JointRoleInfo& info) {
  std::string out(roleName(info.role));
  if (info.role == JointRole::Finger)
    out += " (" + std::string(fingerName(info.finger)) + " segment " +
           std::to_string(info.segment) + ")";
  if (info.side != BodySide::Center && info.role != JointRole::Pelvis &&
      info.role != JointRole::Head)
    out += " on the " + std::string(sideName(info.side)) + " side";
  return out;
}

} // namespace

Result<SkeletonRoles> applyRoleOverrides(const Skeleton& skeleton, SkeletonRoles roles,
                                         std::string_view text, const std::string& file) {
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& error) {
    std::string what = error.what();
    const std::size_t cut = what.find("syntax error");
    return Error{file, lineAt(text, error.byte == 0 ? 0 : error.byte - 1),
                 "not valid JSON (" + (cut == std::string::npos ? what : what.substr(cut)) + ")"};
  }
  if (!root.is_object()) return Error{file, 1, "expected a JSON object with a \"joints\" array"};
  for (const auto& item : root.items())
    if (item.key() != "joints" && item.key() != "fingers" && item.key() != "up" &&
        item.key() != "forward" && item.key() != "unit_cm" && item.key() != "floor")
      return Error{file, 1,
                   "unknown key \"" + item.key() +
                       "\" (expected joints, and optionally fingers, up, forward, unit_cm, floor)"};
  const auto joints = root.find("joints");
  if (joints == root.end() || !joints->is_array())
    return Error{
        file, 1,
        "expected a \"joints\" array of {\"name\", \"role\", \"side\", \"finger\", \"segment\"}"};
  const std::vector<std::size_t> lines = entryLines(text);
  std::map<int, std::size_t> fromFile; // joint -> line
  for (std::size_t i = 0; i < joints->size(); ++i) {
    const Json& entry = (*joints)[i];
    const std::size_t line = i < lines.size() ? lines[i] : 1;
    auto fail = [&](const std::string& message) { return Error{file, line, message}; };
    if (!entry.is_object()) return fail("joints[" + std::to_string(i) + "]: expected an object");
    for (const auto& item : entry.items())
      if (item.key() != "name" && item.key() != "role" && item.key() != "side" &&
          item.key() != "finger" && item.key() != "segment" && item.key() != "source")
        return fail("unknown key \"" + item.key() +
                    "\" (expected name, role, side, finger, segment, source)");
    auto string = [&](const char* key) -> const Json* {
      const auto it = entry.find(key);
      return it != entry.end() && it->is_string() ? &*it : nullptr;
    };
    const Json* name = string("name");
    if (!name) return fail("expected \"name\": the joint's name as a string");
    const int joint = skeleton.find(name->get<std::string>());
    if (joint < 0) return fail("the skeleton has no joint \"" + name->get<std::string>() + "\"");
    if (fromFile.count(joint))
      return fail("joint \"" + name->get<std::string>() + "\" is listed twice (also on line " +
                  std::to_string(fromFile[joint]) + ")");
    const Json* roleText = string("role");
    const auto role = roleText ? parseRole(roleText->get<std::string>()) : std::nullopt;
    if (!role)
      return fail("expected \"role\": one of pelvis, spine, neck, head, face, clavicle, upper_arm, "
                  "forearm, hand, "
                  "finger, upper_leg, lower_leg, foot, toe, twist, helper, other");
    JointRoleInfo info;
    info.role = *role;
    info.source = RoleSource::File;
    if (const auto side = entry.find("side"); side != entry.end()) {
      const auto parsed = side->is_string() ? parseSide(side->get<std::string>()) : std::nullopt;
      if (!parsed) return fail("expected \"side\": left, right or center");
      info.side = *parsed;
    }
    const bool centred = info.role == JointRole::Pelvis || info.role == JointRole::Head;
    const bool limb = info.role == JointRole::Clavicle || info.role == JointRole::UpperArm ||
                      info.role == JointRole::Forearm || info.role == JointRole::Hand ||
                      info.role == JointRole::UpperLeg || info.role == JointRole::LowerLeg ||
                      info.role == JointRole::Foot || info.role == JointRole::Toe;
    if (centred && info.side != BodySide::Center)
      return fail("a " + std::string(roleName(info.role)) + " has \"side\": center");
    if (limb && info.side == BodySide::Center)
      return fail("a " + std::string(roleName(info.role)) + " needs \"side\": left or right");
    if (skeleton.parents[std::size_t(joint)] < 0 && !centred && info.role != JointRole::Other &&
        info.role != JointRole::Helper && info.role != JointRole::Spine)
      return fail("joint \"" + name->get<std::string>() +
                  "\" is a root: it can be pelvis, head, spine, " + "helper or other, not " +
                  std::string(roleName(info.role)));
    const auto finger = entry.find("finger");
    const auto segment = entry.find("segment");
    const bool hasFinger = finger != entry.end() && !finger->is_null();
    const bool hasSegment = segment != entry.end() && !segment->is_null();
    if (info.role == JointRole::Finger) {
      const auto parsed =
          hasFinger && finger->is_string() ? parseFinger(finger->get<std::string>()) : std::nullopt;
      if (!parsed) return fail("a finger needs \"finger\": thumb, index, middle, ring or pinky");
      if (!hasSegment || !segment->is_number_integer() || segment->get<std::int64_t>() < 1 ||
          segment->get<std::int64_t>() > 4)
        return fail("a finger needs \"segment\": 1 to 4, counted from the hand outwards");
      if (info.side == BodySide::Center) return fail("a finger needs \"side\": left or right");
      info.finger = *parsed;
      info.segment = std::uint8_t(segment->get<std::int64_t>());
    } else if (hasFinger || hasSegment) {
      return fail("\"finger\" and \"segment\" are for role finger only (use null)");
    }
    roles.joints[std::size_t(joint)] = info;
    fromFile[joint] = line;
  }
  // A role one joint may hold: two from the file is an error; an inferred holder gives way.
  std::map<std::tuple<JointRole, BodySide, FingerName, int>, int> holders;
  for (const auto& [joint, line] : fromFile) {
    const JointRoleInfo& info = roles.joints[std::size_t(joint)];
    if (!uniqueRole(info.role)) continue;
    const auto [it, inserted] = holders.emplace(uniqueKey(info), joint);
    if (!inserted)
      return Error{file, line,
                   "joint \"" + skeleton.names[std::size_t(joint)] + "\" is given " +
                       describe(info) + ", which \"" + skeleton.names[std::size_t(it->second)] +
                       "\" (line " + std::to_string(fromFile[it->second]) +
                       ") already has: one joint only may have it"};
  }
  for (std::size_t j = 0; j < roles.joints.size(); ++j) {
    JointRoleInfo& info = roles.joints[j];
    if (info.source == RoleSource::File || !uniqueRole(info.role)) continue;
    if (holders.count(uniqueKey(info))) info = JointRoleInfo{JointRole::Other, info.side};
  }
  roles.index(skeleton);
  return roles;
}

Result<SkeletonRoles> loadJointRoles(const Skeleton& skeleton, const std::string& bvhPath,
                                     const std::string& rolesFile) {
  SkeletonRoles roles = inferJointRoles(skeleton);
  std::string path = rolesFile;
  if (path.empty()) {
    const std::string beside = bvhPath + ".roles.json";
    std::error_code ignored;
    if (bvhPath.empty() || !std::filesystem::is_regular_file(beside, ignored)) return roles;
    path = beside;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path, 0, "cannot read the roles file"};
  std::ostringstream text;
  text << in.rdbuf();
  return applyRoleOverrides(skeleton, std::move(roles), text.str(), path);
}

double groundHeight(const Motion& motion, const SkeletonRoles& roles) {
  const Skeleton& skeleton = motion.skeleton;
  std::vector<int> feet;
  for (const auto& side : roles.feet)
    feet.insert(feet.end(), side.begin(), side.end());
  if (feet.empty() || motion.frameCount == 0) return bindFloor(skeleton, roles.up);
  // The joints the feet hang from, so that each sampled frame poses only those.
  std::vector<char> needed(skeleton.jointCount(), 0);
  for (int j : feet)
    for (int k = j; k >= 0 && !needed[std::size_t(k)]; k = skeleton.parents[std::size_t(k)])
      needed[std::size_t(k)] = 1;
  std::vector<std::vector<glm::dvec3>> sites(skeleton.jointCount());
  for (const EndSite& e : skeleton.endSites)
    sites[std::size_t(e.parent)].push_back(e.offset);
  std::vector<char> isFoot(skeleton.jointCount(), 0);
  for (int j : feet)
    isFoot[std::size_t(j)] = 1;
  // Tip joints beyond the toes (`LeftToe_End`) are points of the foot too.
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    if (const int parent = skeleton.parents[j];
        parent >= 0 && std::find(feet.begin(), feet.end(), parent) != feet.end())
      isFoot[j] = needed[j] = 1;
  // At most ~2,000 frames spread over the take: a percentile needs no more.
  const std::size_t step = std::max<std::size_t>(1, motion.frameCount / 2000);
  std::vector<double> lowest;
  std::vector<Transform> locals(skeleton.jointCount()), worlds(skeleton.jointCount());
  for (std::size_t f = 0; f < motion.frameCount; f += step) {
    sampleLocalPose(motion, f, locals);
    double low = 1e300;
    for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
      if (!needed[j]) continue;
      const int parent = skeleton.parents[j];
      worlds[j] = parent >= 0 ? worlds[std::size_t(parent)] * locals[j] : locals[j];
      if (!isFoot[j]) continue;
      low = std::min(low, glm::dot(worlds[j].translation, roles.up));
      for (const glm::dvec3& offset : sites[j])
        low = std::min(low, glm::dot(worlds[j].apply(offset), roles.up));
    }
    lowest.push_back(low);
  }
  // The 5th percentile: feet lifted in a step or a glitch below the floor do not move it.
  const std::size_t at = std::size_t(0.05 * double(lowest.size() - 1));
  std::nth_element(lowest.begin(), lowest.begin() + std::ptrdiff_t(at), lowest.end());
  // A bind pose whose lowest point lies just under the feet marks the ground itself (TWH's
  // body_world at 0, with position channels equal to the OFFSETs): it stands.
  const double bind = bindFloor(skeleton, roles.up);
  return bind <= lowest[at] && lowest[at] - bind <= 2.0 * roles.unitPerCm ? bind : lowest[at];
}

} // namespace twh
