#include "core/motion/ForwardKinematics.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/DyadPlacement.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>

using namespace twh;
using namespace twh::render;

namespace {

struct Pair {
  Motion first = generateDemoMotion({.seconds = 1.0, .seed = 3, .takeNumber = 1});
  Motion second = generateDemoMotion({.seconds = 1.0, .seed = 3, .takeNumber = 2});
  std::shared_ptr<const CharacterMesh> mesh =
      CharacterMesh::build(first.skeleton, inferJointRoles(first.skeleton),
                           bindFloor(first.skeleton, {0, 1, 0}))
          .value();
};

glm::dvec3 hips(const CharacterMesh& mesh, const std::vector<Transform>& pose) {
  return pose[std::size_t(mesh.landmarks().hips)].translation;
}

glm::dvec3 facingOnFloor(const CharacterMesh& mesh, const std::vector<Transform>& pose) {
  glm::dvec3 forward =
      pose[std::size_t(mesh.landmarks().hips)].rotation * glm::dvec3(mesh.frame().forward);
  forward.y = 0.0;
  return glm::normalize(forward);
}

} // namespace

TEST_CASE("two participants captured on one spot are placed apart, facing each other") {
  const Pair pair;
  const CharacterMesh& mesh = *pair.mesh;
  const std::vector<Transform> first = worldPose(pair.first, 0);
  std::vector<Transform> second = worldPose(pair.second, 0);
  const glm::dvec3 before = hips(mesh, second);
  REQUIRE(glm::length(glm::dvec3(before.x, 0, before.z) -
                      glm::dvec3(hips(mesh, first).x, 0, hips(mesh, first).z)) < kDyadOverlapCm);

  const DyadPlacement placement = placePair(mesh, first, mesh, second);
  CHECK(placement.moved);
  CHECK(placement.first.translation == glm::dvec3(0.0));
  CHECK(placement.first.rotation == glm::dquat(1, 0, 0, 0));
  const std::vector<Transform> original = second;
  applyPlacement(placement.second, second);

  const glm::dvec3 gap = hips(mesh, second) - hips(mesh, first);
  CHECK(std::hypot(gap.x, gap.z) == Approx(kDyadSpacingCm * mesh.frame().unit).epsilon(1e-6));
  CHECK(hips(mesh, second).y == Approx(before.y).epsilon(1e-9));
  // The second stands in front of the first and each faces the other.
  const glm::dvec3 towardSecond = glm::normalize(glm::dvec3(gap.x, 0.0, gap.z));
  CHECK(glm::dot(facingOnFloor(mesh, first), towardSecond) == Approx(1.0).epsilon(1e-6));
  CHECK(glm::dot(facingOnFloor(mesh, second), -towardSecond) == Approx(1.0).epsilon(1e-6));
  // A rigid move: the body keeps its shape.
  for (std::size_t j = 1; j < second.size(); ++j)
    CHECK(glm::distance(second[j].translation, second[0].translation) ==
          Approx(glm::distance(original[j].translation, original[0].translation)).margin(1e-6));
}

TEST_CASE("participants the data already places apart keep their positions") {
  const Pair pair;
  const CharacterMesh& mesh = *pair.mesh;
  const std::vector<Transform> first = worldPose(pair.first, 0);
  std::vector<Transform> second = worldPose(pair.second, 0);
  const Transform elsewhere{glm::dquat(1, 0, 0, 0), glm::dvec3(0.0, 0.0, 80.0)};
  applyPlacement(elsewhere, second);
  const DyadPlacement placement = placePair(mesh, first, mesh, second);
  CHECK_FALSE(placement.moved);
  CHECK(placement.second.translation == glm::dvec3(0.0));
  CHECK(placement.second.rotation == glm::dquat(1, 0, 0, 0));
}

TEST_CASE("a pose that does not fit its mesh gives no placement") {
  const Pair pair;
  const std::vector<Transform> first = worldPose(pair.first, 0);
  const std::vector<Transform> shorter(first.begin(), first.end() - 1);
  const DyadPlacement placement = placePair(*pair.mesh, first, *pair.mesh, shorter);
  CHECK_FALSE(placement.moved);
  CHECK(placement.second.translation == glm::dvec3(0.0));
}
