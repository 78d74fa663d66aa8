#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace twh {

/// A rigid transform: rotate, then translate. Composition a * b applies b first.
struct Transform {
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 translation{0.0};

  glm::dvec3 apply(const glm::dvec3& p) const { return rotation * p + translation; }
  Transform operator*(const Transform& child) const {
    return {rotation * child.rotation, rotation * child.translation + translation};
  }
  Transform inverse() const {
    const glm::dquat inv = glm::conjugate(rotation);
    return {inv, -(inv * translation)};
  }
  glm::mat4 matrix() const;
};

} // namespace twh
