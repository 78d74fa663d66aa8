#include "core/motion/FingerDetection.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/BodyParts.h"
#include "render/CharacterMesh.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>

using namespace twh;
using namespace twh::render;

namespace {

const Motion& demo() {
  static const Motion motion = generateDemoMotion({.seconds = 2.0, .seed = 3});
  return motion;
}

std::shared_ptr<const CharacterMesh> demoMesh() {
  static const auto mesh = CharacterMesh::build(demo().skeleton, inferJointRoles(demo().skeleton),
                                                bindFloor(demo().skeleton, {0, 1, 0}))
                               .value();
  return mesh;
}

glm::vec3 skin(const SkinnedVertex& v, const std::vector<glm::mat4>& matrices) {
  glm::vec4 p(0.0f);
  for (int k = 0; k < 4; ++k)
    p += v.weights[k] * (matrices[v.bones[k]] * glm::vec4(v.position, 1.0f));
  return glm::vec3(p);
}

} // namespace

TEST_CASE("joints get the body part of their role") {
  const Skeleton& skeleton = demo().skeleton;
  const std::vector<BodyPart> parts = bodyParts(skeleton, inferJointRoles(skeleton));
  auto part = [&](const char* name) { return parts[std::size_t(skeleton.find(name))]; };
  CHECK(part("b_r_index2") == BodyPart::Index);
  CHECK(part("b_l_thumb1") == BodyPart::Thumb);
  CHECK(part("b_l_forearm") == BodyPart::Forearm);
  CHECK(part("b_l_arm_twist") == BodyPart::UpperArm); // rolls the upper arm
  CHECK(part("b_r_wrist_twist") == BodyPart::Wrist);  // the twist before the hand
  CHECK(part("b_r_wrist") == BodyPart::Hand);
  CHECK(part("b_l_upleg") == BodyPart::Thigh);
  CHECK(part("b_l_leg") == BodyPart::Shin);
  CHECK(part("b_tongue3") == BodyPart::Skipped);
  CHECK(part("b_r_eye") == BodyPart::Skipped);
  CHECK(part("p_navel") == BodyPart::Skipped);
  CHECK(part("body_world") == BodyPart::Skipped); // above the pelvis
  CHECK(part("b_head") == BodyPart::Head);
  CHECK(part("b_head_null") == BodyPart::Head); // the head's top marker
}

TEST_CASE("the body mesh has valid skinning weights over at most four bones") {
  const auto mesh = demoMesh();
  REQUIRE(mesh->vertices().size() > 5000);
  for (const SkinnedVertex& v : mesh->vertices()) {
    float total = 0.0f;
    for (int k = 0; k < 4; ++k) {
      REQUIRE(v.bones[k] < mesh->jointCount());
      REQUIRE(v.weights[k] >= 0.0f);
      total += v.weights[k];
    }
    REQUIRE(total == Approx(1.0f).margin(1e-4));
    REQUIRE(std::abs(glm::length(v.normal) - 1.0f) < 1e-3f);
  }
  for (std::uint32_t index : mesh->indices())
    REQUIRE(index < mesh->vertices().size());
  using Detail = CharacterMesh::Detail;
  CHECK(mesh->body().count % 3 == 0);
  // Full body, coarse body, skeleton: one after the other in the index buffer.
  CHECK(mesh->body(Detail::Coarse).first == mesh->body().first + mesh->body().count);
  CHECK(mesh->skeleton().first ==
        mesh->body(Detail::Coarse).first + mesh->body(Detail::Coarse).count);
}

TEST_CASE("every finger segment carries geometry and face joints carry none") {
  const auto mesh = demoMesh();
  const Skeleton& skeleton = demo().skeleton;
  std::vector<int> dominant(skeleton.jointCount(), 0);
  const auto& indices = mesh->indices();
  for (std::uint32_t i = mesh->body().first; i < mesh->body().first + mesh->body().count; ++i) {
    const SkinnedVertex& v = mesh->vertices()[indices[i]];
    for (int k = 0; k < 4; ++k)
      if (v.weights[k] > 0.5f) ++dominant[v.bones[k]];
  }
  const std::vector<int> fingers = inferJointRoles(skeleton).fingerJoints();
  CHECK(fingers.size() == 32);
  for (int j : fingers) {
    INFO(skeleton.names[std::size_t(j)]);
    CHECK(dominant[std::size_t(j)] > 50);
  }
  for (const char* face : {"b_l_eye", "b_jaw", "b_tongue2", "b_teeth"}) {
    INFO(face);
    CHECK(dominant[std::size_t(skeleton.find(face))] == 0);
  }
  CHECK(mesh->leftHand().count > 0);
  CHECK(mesh->rightHand().count > 0);
  CHECK(mesh->landmarks().leftHand.size() == 17);
  CHECK(mesh->landmarks().rightHand.size() == 17);
}

TEST_CASE("the coarse level has a fraction of the triangles and the same pieces") {
  using Detail = CharacterMesh::Detail;
  const auto mesh = demoMesh();
  const std::uint32_t full = mesh->body(Detail::Full).count;
  const std::uint32_t coarse = mesh->body(Detail::Coarse).count;
  INFO("full " << full / 3 << " triangles, coarse " << coarse / 3);
  CHECK(coarse > 0);
  CHECK(coarse * 2 < full);
  for (auto hand : {&CharacterMesh::leftHand, &CharacterMesh::rightHand}) {
    const IndexRange range = (mesh.get()->*hand)(Detail::Coarse);
    const IndexRange body = mesh->body(Detail::Coarse);
    CHECK(range.count > 0);
    CHECK(range.first >= body.first);
    CHECK(range.first + range.count <= body.first + body.count);
  }
  // Both levels cover the same bones: every bone that carries the full body carries the
  // coarse one.
  std::set<int> fullBones, coarseBones;
  for (auto [detail, bones] :
       {std::pair{Detail::Full, &fullBones}, {Detail::Coarse, &coarseBones}}) {
    const IndexRange range = mesh->body(detail);
    for (std::uint32_t i = range.first; i < range.first + range.count; ++i) {
      const SkinnedVertex& v = mesh->vertices()[mesh->indices()[i]];
      bones->insert(v.bones[std::size_t(std::max_element(v.weights.begin(), v.weights.end()) -
                                        v.weights.begin())]);
    }
  }
  CHECK(coarseBones == fullBones);
}

TEST_CASE("skinning keeps rigidly bound vertices at their distance from the bone") {
  const auto mesh = demoMesh();
  const std::vector<Transform> pose = worldPose(demo(), 120);
  std::vector<glm::mat4> matrices(mesh->jointCount());
  REQUIRE(mesh->skinMatrices(pose, matrices));
  std::size_t checked = 0;
  for (const SkinnedVertex& v : mesh->vertices()) {
    if (v.weights[0] < 0.999f) continue;
    const int bone = v.bones[0];
    const float before = glm::length(v.position - mesh->bindJoints()[std::size_t(bone)]);
    const float after =
        glm::length(skin(v, matrices) - glm::vec3(pose[std::size_t(bone)].translation));
    REQUIRE(after == Approx(before).margin(1e-2));
    ++checked;
  }
  CHECK(checked > 1000);
}

TEST_CASE("the bind pose gives identity skin matrices") {
  const auto mesh = demoMesh();
  std::vector<Transform> bind(mesh->jointCount());
  for (std::size_t j = 0; j < bind.size(); ++j)
    bind[j].translation = glm::dvec3(mesh->bindJoints()[j]);
  std::vector<glm::mat4> matrices(mesh->jointCount());
  REQUIRE(mesh->skinMatrices(bind, matrices));
  for (const glm::mat4& m : matrices)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        REQUIRE(m[c][r] == Approx(c == r ? 1.0f : 0.0f).margin(1e-5));
  std::vector<glm::mat4> tooFew(3);
  CHECK_FALSE(mesh->skinMatrices(bind, tooFew));
}

TEST_CASE("the body faces the feet and stands on the floor at TWH's scale") {
  const BodyFrame& frame = demoMesh()->frame();
  CHECK(frame.forward.z == Approx(1.0f).margin(0.05));
  CHECK(frame.left.x == Approx(1.0f).margin(0.05));
  CHECK(frame.unit == Approx(1.0f).margin(0.05));
  CHECK(frame.floor == Approx(0.0f).margin(1.0));
}

TEST_CASE("skeletons the renderer cannot draw are refused") {
  Skeleton empty;
  CHECK_FALSE(
      CharacterMesh::build(empty, inferJointRoles(empty), bindFloor(empty, {0, 1, 0})).ok());

  Skeleton chain;
  for (int j = 0; j < 300; ++j) {
    chain.names.push_back(std::to_string(j).insert(0, 1, 'j'));
    chain.parents.push_back(j - 1);
    chain.offsets.push_back({0.0, 1.0, 0.0});
    chain.channels.push_back({});
  }
  REQUIRE(chain.validate() == std::nullopt);
  const auto result =
      CharacterMesh::build(chain, inferJointRoles(chain), bindFloor(chain, {0, 1, 0}));
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().message.find("256") != std::string::npos);
}

TEST_CASE("an unknown skeleton still gets a body of tubes") {
  Skeleton skeleton;
  skeleton.names = {"a", "b", "c"};
  skeleton.parents = {-1, 0, 1};
  skeleton.offsets = {{0, 0, 0}, {0, 40, 0}, {0, 40, 0}};
  skeleton.channels.resize(3);
  skeleton.endSites.push_back({2, {0, 20, 0}});
  REQUIRE(skeleton.validate() == std::nullopt);
  const auto mesh =
      CharacterMesh::build(skeleton, inferJointRoles(skeleton), bindFloor(skeleton, {0, 1, 0}));
  REQUIRE(mesh.ok());
  CHECK(mesh.value()->body().count > 0);
  CHECK(mesh.value()->skeleton().count > 0);
}

TEST_CASE("posed vertices stay within their strongest joint's surface reach and a margin") {
  // The offscreen renderer smooths edges only within each joint's surface reach (times
  // 1.15, plus 2 cm) of where the joint is: blended skinning must not carry a vertex past.
  const auto mesh = demoMesh();
  const std::vector<float>& reach = mesh->surfaceReach();
  REQUIRE(reach.size() == mesh->jointCount());
  const auto head = std::size_t(demo().skeleton.find("b_head"));
  const auto wrist = std::size_t(demo().skeleton.find("b_r_wrist"));
  CHECK(reach[head] > 8.0f);   // the skull around it
  CHECK(reach[wrist] < 15.0f); // the palm, not the fingers
  std::vector<glm::mat4> skins(mesh->jointCount());
  for (std::size_t frame : {0, 60, 120, 179}) {
    const std::vector<Transform> pose = worldPose(demo(), frame);
    REQUIRE(mesh->skinMatrices(pose, skins));
    float worstExcess = -1e30f;
    for (const SkinnedVertex& v : mesh->vertices()) {
      const auto strongest = std::max_element(v.weights.begin(), v.weights.end());
      const std::size_t joint = v.bones[std::size_t(strongest - v.weights.begin())];
      const float distance = glm::length(skin(v, skins) - glm::vec3(pose[joint].translation));
      worstExcess = std::max(worstExcess, distance - (reach[joint] * 1.15f + 2.0f));
    }
    INFO("frame " << frame);
    CHECK(worstExcess <= 0.0f);
  }
}
