#include "core/motion/Rotation.h"

#include <array>
#include <catch2/catch.hpp>
#include <cmath>

using namespace twh;

namespace {

/// Angle of the rotation between a and b in degrees; asin of the chord stays accurate near 0.
double angleBetween(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat d = glm::dot(a, b) < 0 ? a + b : a - b;
  return 4.0 * std::asin(std::min(1.0, glm::length(d) / 2.0)) * 180.0 / 3.14159265358979323846;
}

} // namespace

TEST_CASE("axis rotations turn vectors the right way (right-handed, degrees)") {
  const glm::dvec3 x(1, 0, 0), y(0, 1, 0);
  const glm::dvec3 r = axisRotation(2, 90.0) * x; // Z by 90: X -> Y
  CHECK(r.x == Approx(0.0).margin(1e-12));
  CHECK(r.y == Approx(1.0));
  const glm::dvec3 s = axisRotation(0, 90.0) * y; // X by 90: Y -> Z
  CHECK(s.z == Approx(1.0));
}

TEST_CASE("the first listed channel is the outermost rotation, as BVH defines") {
  const std::array<double, 3> degrees{90.0, 90.0, 0.0};
  const std::array<std::uint8_t, 3> zxy{2, 0, 1};
  // Rz(90) * Rx(90) * (0,1,0): Rx turns Y to Z, Rz leaves Z alone.
  const glm::dvec3 v = eulerToQuat(degrees, zxy) * glm::dvec3(0, 1, 0);
  CHECK(v.x == Approx(0.0).margin(1e-12));
  CHECK(v.y == Approx(0.0).margin(1e-12));
  CHECK(v.z == Approx(1.0));
}

TEST_CASE("quatToEuler inverts eulerToQuat for all six orders") {
  const std::array<std::array<std::uint8_t, 3>, 6> orders{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  const std::array<std::array<double, 3>, 6> samples{
      {{10, 20, 30}, {-170, 80, 5}, {45, -60, 135}, {0, 0, 0}, {179, -1, -179}, {-33, 12, 97}}};
  for (const auto& order : orders)
    for (const auto& angles : samples) {
      const glm::dquat q = eulerToQuat(angles, order);
      const auto back = quatToEuler(q, order);
      INFO("order " << int(order[0]) << int(order[1]) << int(order[2]) << " angles " << angles[0]
                    << " " << angles[1] << " " << angles[2]);
      for (int i = 0; i < 3; ++i)
        CHECK(back[i] == Approx(angles[i]).margin(1e-8));
      CHECK(angleBetween(eulerToQuat(back, order), q) < 1e-6);
    }
}

TEST_CASE("at gimbal lock the decomposition still reproduces the rotation") {
  const std::array<std::array<std::uint8_t, 3>, 3> orders{{{2, 0, 1}, {0, 1, 2}, {1, 2, 0}}};
  for (const auto& order : orders)
    for (double middle : {90.0, -90.0}) {
      const std::array<double, 3> angles{30.0, middle, 25.0};
      const glm::dquat q = eulerToQuat(angles, order);
      const auto back = quatToEuler(q, order);
      CHECK(angleBetween(eulerToQuat(back, order), q) < 1e-5);
    }
}

TEST_CASE("one- and two-axis channels decompose about their own axes") {
  const std::array<std::uint8_t, 1> z{2};
  const std::array<double, 1> a{-120.0};
  CHECK(quatToEuler(eulerToQuat(a, z), z)[0] == Approx(-120.0));
  const std::array<std::uint8_t, 2> xy{0, 1};
  const std::array<double, 2> b{20.0, -35.0};
  const auto back = quatToEuler(eulerToQuat(b, xy), xy);
  CHECK(back[0] == Approx(20.0));
  CHECK(back[1] == Approx(-35.0));
}

TEST_CASE("unwrapping and hemisphere alignment keep tracks continuous") {
  CHECK(unwrapDegrees(-179.0, 179.0) == Approx(181.0));
  CHECK(unwrapDegrees(10.0, 725.0) == Approx(730.0));
  const glm::dquat q = axisRotation(1, 30.0);
  CHECK(alignHemisphere(-q, q).w == Approx(q.w));
}
