#include "render/DyadPlacement.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace twh::render {
namespace {

/// The hips' position projected onto the floor plane through the origin (up removed).
glm::dvec3 onFloor(const glm::dvec3& point, const glm::dvec3& up) {
  return point - glm::dot(point, up) * up;
}

/// The direction the hips face, projected onto the floor plane and normalised; the mesh's
/// bind forward when the hips face straight up or down.
glm::dvec3 facing(const CharacterMesh& mesh, std::span<const Transform> pose,
                  const glm::dvec3& up) {
  const glm::dvec3 bindForward(mesh.frame().forward);
  const glm::dvec3 forward =
      onFloor(pose[std::size_t(mesh.landmarks().hips)].rotation * bindForward, up);
  const double length = glm::length(forward);
  return length > 1e-9 ? forward / length : glm::normalize(onFloor(bindForward, up));
}

/// Signed angle about `up` that turns `from` onto `to` (both on the floor plane).
double angleAbout(const glm::dvec3& from, const glm::dvec3& to, const glm::dvec3& up) {
  return std::atan2(glm::dot(glm::cross(from, to), up), glm::dot(from, to));
}

} // namespace

DyadPlacement placePair(const CharacterMesh& firstMesh, std::span<const Transform> firstPose,
                        const CharacterMesh& secondMesh, std::span<const Transform> secondPose) {
  DyadPlacement placement;
  if (firstPose.size() != firstMesh.jointCount() || secondPose.size() != secondMesh.jointCount())
    return placement;
  const glm::dvec3 up = glm::normalize(glm::dvec3(firstMesh.frame().up));
  const double unit = firstMesh.frame().unit;
  const glm::dvec3 firstHips = firstPose[std::size_t(firstMesh.landmarks().hips)].translation;
  const glm::dvec3 secondHips = secondPose[std::size_t(secondMesh.landmarks().hips)].translation;
  if (glm::length(onFloor(secondHips - firstHips, up)) >= kDyadOverlapCm * unit) return placement;

  const glm::dvec3 ahead = facing(firstMesh, firstPose, up);
  const double turn = angleAbout(facing(secondMesh, secondPose, up), -ahead, up);
  const glm::dquat rotation = glm::angleAxis(turn, up);
  // Turn about the second's hips, then slide its hips (kept at their height) to the spot.
  const glm::dvec3 spot =
      onFloor(firstHips, up) + kDyadSpacingCm * unit * ahead + glm::dot(secondHips, up) * up;
  placement.second = {rotation, spot - rotation * secondHips};
  placement.moved = true;
  return placement;
}

void applyPlacement(const Transform& placement, std::span<Transform> pose) {
  for (Transform& joint : pose)
    joint = placement * joint;
}

} // namespace twh::render
