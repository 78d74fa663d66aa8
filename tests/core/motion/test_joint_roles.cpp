#include "core/motion/BvhReader.h"
#include "core/motion/FingerDetection.h"
#include "core/motion/JointRoles.h"
#include "tests/support/MalformedCorpus.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <sstream>

using namespace twh;
namespace fs = std::filesystem;

namespace {

const fs::path kFamilies = fs::path(TWH_TEST_DATA) / "bvh" / "families";

Motion readFamily(const std::string& stem) {
  auto file = readBvh(kFamilies / (stem + ".bvh"));
  REQUIRE(file.ok());
  return std::move(file->motion);
}

/// "name role side finger segment", as in the .roles files beside the families' BVHs.
std::string describe(const Skeleton& skeleton, const SkeletonRoles& roles, std::size_t j) {
  const JointRoleInfo& info = roles.joints[j];
  const bool finger = info.role == JointRole::Finger;
  return skeleton.names[j] + " " + std::string(roleName(info.role)) + " " +
         std::string(sideName(info.side)) + " " +
         (finger ? std::string(fingerName(info.finger)) : "-") + " " +
         (finger ? std::to_string(info.segment) : "-");
}

} // namespace

TEST_CASE("every naming family gets the roles an expert gives it, joint by joint") {
  for (const char* stem : {"twh", "mixamo", "cmu", "biovision", "humanik", "optitrack", "xsens",
                           "blender", "no_left_hand", "upper_body", "renamed"}) {
    INFO(stem);
    const Motion motion = readFamily(stem);
    const SkeletonRoles roles = inferJointRoles(motion.skeleton);
    std::istringstream truth(test::readText(kFamilies / (std::string(stem) + ".roles")));
    std::string line;
    std::size_t j = 0;
    for (; std::getline(truth, line); ++j) {
      REQUIRE(j < motion.skeleton.jointCount());
      std::istringstream words(line);
      std::string name, role, side, finger, segment;
      words >> name >> role >> side >> finger >> segment;
      CHECK(describe(motion.skeleton, roles, j) ==
            name + " " + role + " " + side + " " + finger + " " + segment);
    }
    CHECK(j == motion.skeleton.jointCount());
  }
}

TEST_CASE("the chain alone gives a renamed, reordered skeleton the roles its names gave") {
  // renamed.bvh is mixamo.bvh with joints j1..jN in another order and siblings shuffled.
  const Motion named = readFamily("mixamo");
  const Motion renamed = readFamily("renamed");
  const SkeletonRoles a = inferJointRoles(named.skeleton);
  const SkeletonRoles b = inferJointRoles(renamed.skeleton);
  std::istringstream map(test::readText(kFamilies / "renamed.map"));
  std::string from, to;
  int mapped = 0;
  while (map >> from >> to) {
    const int i = renamed.skeleton.find(from), k = named.skeleton.find(to);
    REQUIRE(i >= 0);
    REQUIRE(k >= 0);
    INFO(from << " = " << to);
    CHECK(b.joints[std::size_t(i)].role == a.joints[std::size_t(k)].role);
    CHECK(b.joints[std::size_t(i)].side == a.joints[std::size_t(k)].side);
    CHECK(b.joints[std::size_t(i)].finger == a.joints[std::size_t(k)].finger);
    CHECK(b.joints[std::size_t(i)].segment == a.joints[std::size_t(k)].segment);
    CHECK(b.joints[std::size_t(i)].source == RoleSource::Chain);
    ++mapped;
  }
  CHECK(mapped == int(named.skeleton.jointCount()));
}

TEST_CASE("names settle what the chain leaves open and say so") {
  // Biovision's LeftShoulder is the upper arm because LeftCollar comes before it.
  const Motion motion = readFamily("biovision");
  const SkeletonRoles roles = inferJointRoles(motion.skeleton);
  const auto& shoulder = roles.joints[std::size_t(motion.skeleton.find("LeftShoulder"))];
  CHECK(shoulder.role == JointRole::UpperArm);
  const Motion twh = readFamily("twh");
  const SkeletonRoles twhRoles = inferJointRoles(twh.skeleton);
  // Which of two coincident joints is the twist only the name can tell.
  CHECK(twhRoles.joints[std::size_t(twh.skeleton.find("b_r_foot_twist"))].source ==
        RoleSource::Name);
  CHECK(twhRoles.joints[std::size_t(twh.skeleton.find("b_r_upleg"))].source == RoleSource::Chain);
}

TEST_CASE("the structures read from the roles: chains, hands, fingers, stance") {
  const Motion twh = readFamily("twh");
  const SkeletonRoles roles = inferJointRoles(twh.skeleton);
  auto names = [&](const std::vector<int>& joints) {
    std::string out;
    for (int j : joints)
      out += (out.empty() ? "" : " ") + twh.skeleton.names[std::size_t(j)];
    return out;
  };
  CHECK(names(roles.spineChain) == "b_root b_spine0 b_spine1 b_spine2 b_spine3 b_neck0 b_head");
  CHECK(names(roles.armChains[kLeft]) ==
        "b_l_shoulder p_l_scap b_l_arm b_l_arm_twist b_l_forearm b_l_wrist_twist b_l_wrist");
  CHECK(roles.fingerJointCount(kLeft) == 16);
  CHECK(roles.fingerJointCount(kRight) == 16);
  // The file lists the right hand's index first; the roles put the thumb first on both hands.
  CHECK(twh.skeleton.names[std::size_t(roles.fingers[kRight][0][0])] == "b_r_thumb0");
  CHECK(twh.skeleton.names[std::size_t(roles.fingers[kRight][4][2])] == "b_r_pinky3");
  CHECK(roles.up == glm::dvec3(0, 1, 0));
  CHECK(roles.forward.z > 0.99);
  CHECK(roles.unitPerCm == Approx(1.0).epsilon(0.02));

  const Motion optitrack = readFamily("optitrack"); // metres
  const SkeletonRoles metres = inferJointRoles(optitrack.skeleton);
  CHECK(metres.unitPerCm == Approx(0.01).epsilon(0.05));
  CHECK(metres.fingerJointCount(kLeft) == 15);

  const Motion oneHand = readFamily("no_left_hand");
  const SkeletonRoles missing = inferJointRoles(oneHand.skeleton);
  CHECK(missing.hands[kLeft] == -1);
  CHECK(missing.hands[kRight] >= 0);
  CHECK(missing.fingerJointCount(kLeft) == 0);
}

TEST_CASE("finger capture is found whatever the fingers are called") {
  for (const char* stem :
       {"mixamo", "biovision", "humanik", "optitrack", "xsens", "blender", "renamed"}) {
    INFO(stem);
    const FingerStatus status = detectFingers(readFamily(stem));
    CHECK(status.jointCount >= 30);
    CHECK(status.hasFingers());
  }
  CHECK(detectFingers(readFamily("cmu")).jointCount == 6);
}

TEST_CASE("the floor is where the feet are over the take, not where the OFFSETs put them") {
  // Every family but TWH has a root OFFSET of 0 and its height in Yposition: the bind pose
  // stands with the hips at 0 and the feet far below, the motion with the toes at 0.
  for (const char* stem :
       {"mixamo", "cmu", "biovision", "humanik", "optitrack", "xsens", "blender"}) {
    INFO(stem);
    const Motion motion = readFamily(stem);
    const SkeletonRoles roles = inferJointRoles(motion.skeleton);
    const double cm = roles.unitPerCm;
    CHECK(std::abs(groundHeight(motion, roles)) < 0.5 * cm);
    CHECK(bindFloor(motion.skeleton, roles.up) < -50.0 * cm);
  }
  // TWH's positions equal the OFFSETs, and body_world at 0 marks the ground under the toes.
  const Motion twh = readFamily("twh");
  const SkeletonRoles roles = inferJointRoles(twh.skeleton);
  CHECK(groundHeight(twh, roles) == 0.0);
  // Without feet the bind pose is all there is.
  const Motion upper = readFamily("upper_body");
  const SkeletonRoles upperRoles = inferJointRoles(upper.skeleton);
  CHECK(groundHeight(upper, upperRoles) == bindFloor(upper.skeleton, upperRoles.up));
}

TEST_CASE("the floor ignores a few frames with the feet far below it") {
  Motion motion = readFamily("mixamo");
  const SkeletonRoles roles = inferJointRoles(motion.skeleton);
  // Repeat the frames to 100 and sink the root by a metre in two of them.
  const std::size_t width = motion.skeleton.channelCount;
  std::vector<double> first(motion.values.begin(), motion.values.begin() + std::ptrdiff_t(width));
  motion.values.clear();
  for (int f = 0; f < 100; ++f)
    motion.values.insert(motion.values.end(), first.begin(), first.end());
  motion.frameCount = 100;
  const int y = motion.skeleton.sampling[0].position[1];
  motion.frame(10)[std::size_t(y)] -= 100.0;
  motion.frame(60)[std::size_t(y)] -= 100.0;
  CHECK(std::abs(groundHeight(motion, roles)) < 0.5);
}

TEST_CASE("a roles file overrides what it names and only that") {
  const Motion motion = readFamily("mixamo");
  const std::string text = R"({
  "joints": [
    {"name": "mixamorig:Spine2", "role": "neck", "side": "center"},
    {"name": "mixamorig:LeftHandThumb4", "role": "finger", "side": "left", "finger": "thumb", "segment": 4,
     "source": "file"}
  ]
})";
  auto roles = applyRoleOverrides(motion.skeleton, inferJointRoles(motion.skeleton), text,
                                  "take.roles.json");
  REQUIRE(roles.ok());
  const auto& spine2 = roles->joints[std::size_t(motion.skeleton.find("mixamorig:Spine2"))];
  CHECK(spine2.role == JointRole::Neck);
  CHECK(spine2.source == RoleSource::File);
  CHECK(roles->fingers[kLeft][0].size() == 4);
  CHECK(roles->joints[std::size_t(motion.skeleton.find("mixamorig:Spine1"))].source ==
        RoleSource::Chain);

  // A role one joint may hold moves to the file's joint; the inferred holder gives it up.
  auto moved = applyRoleOverrides(motion.skeleton, inferJointRoles(motion.skeleton),
                                  R"({"joints": [{"name": "mixamorig:Spine", "role": "pelvis"}]})",
                                  "r.json");
  REQUIRE(moved.ok());
  CHECK(moved->pelvis == motion.skeleton.find("mixamorig:Spine"));
  CHECK(moved->joints[std::size_t(motion.skeleton.find("mixamorig:Hips"))].role ==
        JointRole::Other);
}

TEST_CASE("a roles file beside the take is read, and --roles wins over it") {
  const fs::path dir = fs::temp_directory_path() / "twh-roles-test";
  fs::create_directories(dir);
  const fs::path bvh = dir / "take.bvh";
  fs::copy_file(kFamilies / "mixamo.bvh", bvh, fs::copy_options::overwrite_existing);
  const Motion motion = readFamily("mixamo");
  std::ofstream(bvh.string() + ".roles.json")
      << R"({"joints": [{"name": "mixamorig:Neck", "role": "spine"}]})";
  auto beside = loadJointRoles(motion.skeleton, bvh.string());
  REQUIRE(beside.ok());
  CHECK(beside->joints[std::size_t(motion.skeleton.find("mixamorig:Neck"))].role ==
        JointRole::Spine);
  std::ofstream(dir / "other.json")
      << R"({"joints": [{"name": "mixamorig:Neck", "role": "helper"}]})";
  auto given = loadJointRoles(motion.skeleton, bvh.string(), (dir / "other.json").string());
  REQUIRE(given.ok());
  CHECK(given->joints[std::size_t(motion.skeleton.find("mixamorig:Neck"))].role ==
        JointRole::Helper);
  auto absent = loadJointRoles(motion.skeleton, bvh.string(), (dir / "absent.json").string());
  REQUIRE_FALSE(absent.ok());
  CHECK(absent.error().text() == (dir / "absent.json").string() + ": cannot read the roles file");
  fs::remove_all(dir);
}

TEST_CASE("every malformed roles file is refused with its line and what was expected") {
  const Motion motion = readFamily("mixamo");
  const int checked = test::checkMalformedCorpus("roles", ".json", [&](const fs::path& file) {
    return test::errorText(loadJointRoles(motion.skeleton, "", file.string()));
  });
  CHECK(checked >= 16);
}

TEST_CASE("a body without a head keeps both arms") {
  // Mixamo without its neck and head: no branch of the chest points up.
  const Skeleton full = readFamily("mixamo").skeleton;
  const int neck = full.find("mixamorig:Neck");
  Skeleton headless;
  std::vector<int> kept(full.jointCount(), -1);
  std::uint32_t first = 0;
  std::vector<char> dropped(full.jointCount(), 0);
  for (std::size_t j = 0; j < full.jointCount(); ++j) {
    const int parent = full.parents[j];
    dropped[j] = int(j) == neck || (parent >= 0 && dropped[std::size_t(parent)]);
    if (dropped[j]) continue;
    kept[j] = int(headless.jointCount());
    headless.names.push_back(full.names[j]);
    headless.parents.push_back(parent < 0 ? -1 : kept[std::size_t(parent)]);
    headless.offsets.push_back(full.offsets[j]);
    JointChannels channels = full.channels[j];
    channels.first = first;
    first += channels.count;
    headless.channels.push_back(channels);
  }
  for (const EndSite& site : full.endSites)
    if (kept[std::size_t(site.parent)] >= 0)
      headless.endSites.push_back({kept[std::size_t(site.parent)], site.offset});
  REQUIRE(headless.validate() == std::nullopt);
  REQUIRE(headless.find("mixamorig:Head") < 0);
  const SkeletonRoles roles = inferJointRoles(headless);
  CHECK(roles.head == -1);
  CHECK(roles.hands[kLeft] == headless.find("mixamorig:LeftHand"));
  CHECK(roles.hands[kRight] == headless.find("mixamorig:RightHand"));
  CHECK(roles.fingerJointCount(kLeft) == 15);
  CHECK(roles.missingParts() == std::vector<std::string>{"head"});
}
