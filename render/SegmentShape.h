#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

namespace twh::render {

/// Which hand a piece of the body belongs to; hands are drawn alone for ghost overlays.
enum class HandSide { None, Left, Right };

/// One piece of the generated body at the bind pose: a tapered tube with an elliptical
/// cross-section from `start` to `end`, closed by half-ellipsoid caps. Radii are half the
/// width (along `widthHint` made perpendicular to the axis) and half the thickness. A
/// segment of (nearly) zero length with long caps is an ellipsoid (the head).
struct SegmentShape {
  int bone = -1; ///< joint whose transform carries the piece
  glm::vec3 start{0.0f};
  glm::vec3 end{0.0f};
  glm::vec2 startRadius{1.0f};
  glm::vec2 endRadius{1.0f};
  float startCap = 1.0f; ///< axial length of the cap at `start`
  float endCap = 1.0f;
  glm::vec3 widthHint{1.0f, 0.0f, 0.0f};
  int around = 20;        ///< vertices around a ring
  int fewestCapRings = 4; ///< a cap has a third of `around` rings, this many to 7
  HandSide hand = HandSide::None;
};

/// Tessellates a segment: positions and unit normals appended to the vectors, triangles
/// (indices into the vectors) to `indices`.
void tessellateSegment(const SegmentShape& shape, std::vector<glm::vec3>& positions,
                       std::vector<glm::vec3>& normals, std::vector<unsigned>& indices);

} // namespace twh::render
