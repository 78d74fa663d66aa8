#include "core/motion/Rotation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_access.hpp>
#include <glm/mat3x3.hpp>

namespace twh {

namespace {

constexpr double kDegrees = 180.0 / 3.14159265358979323846;

} // namespace

glm::dquat axisRotation(int axis, double degrees) {
  const double half = 0.5 * degrees / kDegrees;
  const double s = std::sin(half);
  glm::dquat q(std::cos(half), 0.0, 0.0, 0.0);
  q[axis] = s; // glm::dquat indexes x, y, z, w
  return q;
}

glm::dquat eulerToQuat(std::span<const double> degrees, std::span<const std::uint8_t> axes) {
  glm::dquat q(1.0, 0.0, 0.0, 0.0);
  for (std::size_t i = 0; i < axes.size(); ++i)
    q = q * axisRotation(axes[i], degrees[i]);
  return q;
}

std::array<double, 3> quatToEuler(const glm::dquat& q, std::span<const std::uint8_t> axes) {
  std::array<double, 3> out{0.0, 0.0, 0.0};
  if (axes.empty()) return out;
  if (axes.size() == 1) {
    // The signed angle of the rotation's component about the one axis.
    const double w = q.w, a = q[axes[0]];
    out[0] = 2.0 * std::atan2(a, w) * kDegrees;
    out[0] = unwrapDegrees(out[0], 0.0);
    return out;
  }
  // Complete two axes with the remaining one, solve the three-axis case, and keep the first
  // two angles (the third is ~0 when the rotation is representable).
  std::uint8_t i = axes[0], j = axes[1];
  std::uint8_t k = axes.size() == 3 ? axes[2] : std::uint8_t(3 - i - j);
  const glm::dmat3 m = glm::mat3_cast(q);
  auto at = [&](int row, int col) { return m[col][row]; }; // glm is column-major
  // For R = Ri(a) Rj(b) Rk(c): with s = +1 for a cyclic order (XYZ, YZX, ZXY), -1 otherwise,
  // R(i,k) = s sin b, R(j,k) = -s sin a cos b, R(k,k) = cos a cos b,
  // R(i,j) = -s cos b sin c, R(i,i) = cos b cos c.
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;
  const double sinB = std::clamp(s * at(i, k), -1.0, 1.0);
  double a, b, c;
  b = std::asin(sinB);
  if (std::abs(sinB) < 1.0 - 1e-12) {
    a = std::atan2(-s * at(j, k), at(k, k));
    c = std::atan2(-s * at(i, j), at(i, i));
  } else {
    // Gimbal lock: only a + c (or a - c) is defined; put it all into a.
    c = 0.0;
    a = std::atan2(s * at(k, j), at(j, j));
  }
  out = {a * kDegrees, b * kDegrees, c * kDegrees};
  return out;
}

double unwrapDegrees(double degrees, double reference) {
  return degrees - 360.0 * std::round((degrees - reference) / 360.0);
}

glm::dquat alignHemisphere(const glm::dquat& q, const glm::dquat& reference) {
  return glm::dot(q, reference) < 0.0 ? -q : q;
}

} // namespace twh
