#pragma once

#include <array>
#include <glm/gtc/quaternion.hpp>
#include <span>

namespace twh {

/// Rotation about axis 0/1/2 (X/Y/Z) by an angle in degrees.
glm::dquat axisRotation(int axis, double degrees);

/// R = R(axes[0], degrees[0]) * R(axes[1], degrees[1]) * ...: the BVH convention, where
/// the first listed channel is the outermost rotation. count is 0 to 3.
glm::dquat eulerToQuat(std::span<const double> degrees, std::span<const std::uint8_t> axes);

/// Inverse of eulerToQuat for three distinct axes (any of the six Tait-Bryan orders):
/// angles in degrees, the middle one in [-90, 90], the others in (-180, 180]. At gimbal lock
/// the last angle is set to 0. For one or two axes the rotation must be representable;
/// the result is the best fit about those axes.
std::array<double, 3> quatToEuler(const glm::dquat& q, std::span<const std::uint8_t> axes);

/// The angle equal to `degrees` modulo 360 that is closest to `reference`: keeps Euler
/// curves continuous when they are written back to channels.
double unwrapDegrees(double degrees, double reference);

/// q or -q, whichever is closer to `reference` (sign continuity of quaternion tracks).
glm::dquat alignHemisphere(const glm::dquat& q, const glm::dquat& reference);

} // namespace twh
