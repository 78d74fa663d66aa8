#pragma once

#include "core/motion/JointRoles.h"
#include "core/motion/Skeleton.h"
#include "render/BodyParts.h"
#include "render/SegmentShape.h"

#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace twh::render {

/// Where a skeleton stands: the floor height (from the feet over the take), which way it
/// faces at its bind pose, and its size in file units per centimetre of an adult of 172 cm
/// (1 for TWH's centimetres).
struct BodyFrame {
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec3 forward{0.0f, 0.0f, 1.0f};
  glm::vec3 left{1.0f, 0.0f, 0.0f};
  float unit = 1.0f;
  float floor = 0.0f;
};

/// Bind-pose world positions of a skeleton: joints first, then one entry per end site.
struct BindPositions {
  std::vector<glm::vec3> joints;
  std::vector<glm::vec3> endSites;
};

/// Joint positions with every rotation zero and every joint at its OFFSET (the BVH bind).
BindPositions bindPositions(const Skeleton& skeleton);

/// The frame of a body standing on `floor` (groundHeight of its take): facing along its
/// feet (the roles' forward without feet), its unit from the bind pose's height (the roles'
/// unit, measured on the arm, without feet or a head). Y is up: the renderer's floor is
/// horizontal.
BodyFrame bodyFrame(const Skeleton& skeleton, const SkeletonRoles& roles, const BindPositions& bind,
                    double floor);

/// The pieces of a person shaped from the skeleton's body parts and bind positions:
/// pelvis, torso, neck, head with a nose, shoulders, arms, palms, every finger segment,
/// legs and feet. Joints of unknown parts get a tube proportional to their length; face
/// joints and helpers get nothing.
std::vector<SegmentShape> bodyShapes(const Skeleton& skeleton, const SkeletonRoles& roles,
                                     const BindPositions& bind, const BodyFrame& frame);

/// The skeleton view: a four-sided tapered bone from every drawn joint to each child and
/// end site, and a ball at every drawn joint.
std::vector<SegmentShape> skeletonShapes(const Skeleton& skeleton, const SkeletonRoles& roles,
                                         const BindPositions& bind, const BodyFrame& frame);

} // namespace twh::render
