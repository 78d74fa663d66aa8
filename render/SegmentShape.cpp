#include "render/SegmentShape.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace twh::render {
namespace {

constexpr float kPi = 3.14159265358979f;
/// Rings of a cap: a third of the vertices around (small pieces, such as finger
/// segments, are drawn with few vertices around and need fewer rings), up to 7.
int capRings(const SegmentShape& shape) {
  return std::clamp(shape.around / 3, shape.fewestCapRings, 7);
}

/// A unit axis and two unit directions perpendicular to it, the first as close to `hint`
/// as possible.
struct Frame {
  glm::vec3 axis, width, thickness;
};

Frame segmentFrame(const SegmentShape& shape) {
  glm::vec3 axis = shape.end - shape.start;
  axis = glm::length(axis) > 1e-6f ? glm::normalize(axis) : glm::vec3(0, 1, 0);
  glm::vec3 width = shape.widthHint - axis * glm::dot(shape.widthHint, axis);
  if (glm::length(width) < 1e-4f) {
    const glm::vec3 other = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    width = other - axis * glm::dot(other, axis);
  }
  width = glm::normalize(width);
  return {axis, width, glm::cross(axis, width)};
}

} // namespace

void tessellateSegment(const SegmentShape& shape, std::vector<glm::vec3>& positions,
                       std::vector<glm::vec3>& normals, std::vector<unsigned>& indices) {
  const Frame frame = segmentFrame(shape);
  const float length = glm::length(shape.end - shape.start);
  const glm::vec2 r0 = shape.startRadius, r1 = shape.endRadius;
  const float meanRadius = 0.25f * (r0.x + r0.y + r1.x + r1.y);
  const int bodyRings = std::clamp(int(std::ceil(length / std::max(meanRadius, 1e-3f))) + 1, 2, 12);
  const float slope = length > 1e-6f ? -0.5f * ((r1.x + r1.y) - (r0.x + r0.y)) / length : 0.0f;

  const int capRingCount = capRings(shape);
  const auto base = unsigned(positions.size());
  int rings = 0;
  // One ring: `along` from `start` on the axis, section radii `radius` scaled by `scale`;
  // the normal of an ellipsoid cap (gradient of the implicit form) or of the tapered tube.
  auto addRing = [&](float along, glm::vec2 radius, float scale, float capCos, float cap,
                     bool onCap) {
    for (int k = 0; k < shape.around; ++k) {
      const float u = 2.0f * kPi * float(k) / float(shape.around);
      const float c = std::cos(u), s = std::sin(u);
      const glm::vec3 radial =
          frame.width * (c * radius.x * scale) + frame.thickness * (s * radius.y * scale);
      positions.push_back(shape.start + frame.axis * along + radial);
      glm::vec3 normal;
      if (onCap)
        normal = frame.width * (c * scale / radius.x) + frame.thickness * (s * scale / radius.y) +
                 frame.axis * (capCos / cap);
      else
        normal = frame.width * (c / radius.x) + frame.thickness * (s / radius.y) +
                 frame.axis * (slope / std::max(meanRadius * meanRadius, 1e-6f));
      normals.push_back(glm::normalize(normal));
    }
    ++rings;
  };
  for (int i = 0; i <= capRingCount; ++i) {
    const float theta = 0.5f * kPi * float(i) / float(capRingCount);
    addRing(-shape.startCap * std::cos(theta), r0, std::sin(theta), -std::cos(theta),
            shape.startCap, true);
  }
  for (int i = 1; i < bodyRings - 1; ++i) {
    const float t = float(i) / float(bodyRings - 1);
    addRing(t * length, r0 + (r1 - r0) * t, 1.0f, 0.0f, 1.0f, false);
  }
  for (int i = capRingCount; i >= 0; --i) {
    const float theta = 0.5f * kPi * float(i) / float(capRingCount);
    addRing(length + shape.endCap * std::cos(theta), r1, std::sin(theta), std::cos(theta),
            shape.endCap, true);
  }
  const auto n = unsigned(shape.around);
  for (int ring = 0; ring + 1 < rings; ++ring) {
    for (unsigned k = 0; k < n; ++k) {
      const unsigned a = base + unsigned(ring) * n + k;
      const unsigned b = base + unsigned(ring) * n + (k + 1) % n;
      const unsigned c = a + n, d = b + n;
      indices.insert(indices.end(), {a, b, c, b, d, c});
    }
  }
}

} // namespace twh::render
