#pragma once

#include "core/Error.h"
#include "core/motion/Skeleton.h"
#include "core/motion/Transform.h"
#include "render/BodyShapes.h"

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <vector>

namespace twh::render {

/// A vertex of a skinned mesh: bind-pose position and normal, up to four bones with
/// weights that sum to 1 (linear-blend skinning).
struct SkinnedVertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  std::array<std::uint8_t, 4> bones{};
  std::array<float, 4> weights{};
};

/// A run of triangles in CharacterMesh::indices.
struct IndexRange {
  std::uint32_t first = 0;
  std::uint32_t count = 0;
};

/// A body piece seen from above, for the floor's contact shadow: a capsule from a to b
/// (bind pose) of the given radius, carried by `bone`.
struct ShadowCapsule {
  int bone = -1;
  glm::vec3 a{0.0f};
  glm::vec3 b{0.0f};
  float radius = 1.0f;
};

/// One hand as the hand cameras see it: its wrist (-1: the skeleton has no such hand) and
/// its fingers thumb..pinky, each from the knuckle outwards.
struct HandLandmarks {
  int wrist = -1;
  std::vector<std::vector<int>> fingers;
};

/// Joints the cameras frame: the pelvis (or the first joint) and each hand with all its
/// fingers (empty when the skeleton has no such hand), from the joints' roles.
struct Landmarks {
  int hips = 0;
  std::vector<int> leftHand;
  std::vector<int> rightHand;
  std::array<HandLandmarks, 2> hands; ///< by kLeft / kRight
};

/// The skinned body of a character model (an imported asset) bound to a skeleton, to be
/// drawn instead of the generated one: vertices (bones are skeleton joints) and triangles
/// in the model's space, and for every skeleton joint the map from the model's space to
/// the skeleton's bind pose (world space with every rotation zero) as that joint carries
/// the model (its bind pose retargeted onto the skeleton's).
struct ImportedBody {
  std::vector<SkinnedVertex> vertices;
  std::vector<std::uint32_t> indices;
  std::vector<glm::dmat4> modelToBind; ///< one per skeleton joint, invertible
};

/// The drawable character of one skeleton, generated at load time with no asset: a body
/// (pelvis, torso, head, limbs, palms and every finger segment) whose vertices are skinned
/// smoothly to the nearby bones, and a bones-and-joints skeleton, both in one vertex array.
/// The bind pose is the OFFSET pose (all rotations zero); a pose's skin matrices are
/// world(pose) * inverse(world(bind)). Immutable once built; shared between scenes.
class CharacterMesh {
public:
  /// Largest skeleton the GPU skinning accepts (a 16 KB uniform block of matrices).
  static constexpr std::size_t kMaxBones = 256;

  /// Builds the meshes of a skeleton with these roles standing on `floor` (groundHeight of
  /// its take); refuses an empty skeleton or one with more than kMaxBones joints.
  static Result<std::shared_ptr<const CharacterMesh>>
  build(const Skeleton& skeleton, const SkeletonRoles& roles, double floor);
  /// The same with an imported model's body instead of the generated one (the skeleton
  /// view and the floor's shadow still come from the generated shapes); refuses a body
  /// whose modelToBind does not have one map per joint or whose vertices name no joint.
  static Result<std::shared_ptr<const CharacterMesh>> build(const Skeleton& skeleton,
                                                            const SkeletonRoles& roles,
                                                            double floor, const ImportedBody& body);

  /// How finely the body is tessellated: Coarse has half the vertices around each piece of
  /// the trunk and a third around the hands' (8,680 triangles for the TWH skeleton, 1,398 a
  /// hand, against 31,104 and 6,212), for views where the body is small on screen. An imported body
  /// has one level: both give it.
  enum class Detail { Full, Coarse };

  const std::vector<SkinnedVertex>& vertices() const { return vertices_; }
  const std::vector<std::uint32_t>& indices() const { return indices_; }
  /// The whole body; leftHand and rightHand are sub-ranges of it (palm and fingers).
  IndexRange body(Detail detail = Detail::Full) const { return levels_[int(detail)].body; }
  IndexRange leftHand(Detail detail = Detail::Full) const { return levels_[int(detail)].leftHand; }
  IndexRange rightHand(Detail detail = Detail::Full) const {
    return levels_[int(detail)].rightHand;
  }
  /// Bones and joint balls.
  IndexRange skeleton() const { return skeleton_; }
  const std::vector<ShadowCapsule>& shadowCapsules() const { return shadowCapsules_; }
  const BodyFrame& frame() const { return frame_; }
  const Landmarks& landmarks() const { return landmarks_; }
  std::size_t jointCount() const { return inverseBind_.size(); }
  /// Bind-pose world position of each joint.
  const std::vector<glm::vec3>& bindJoints() const { return bind_.joints; }
  /// For each joint, how far (scene units) from it the surface it carries most (the
  /// vertices it weighs most) reaches at the bind pose; 0 for a joint that carries none.
  const std::vector<float>& surfaceReach() const { return surfaceReach_; }

  /// Skin matrices for a pose of world transforms (jointCount() of each); `out` must hold
  /// jointCount() matrices. Returns false, writing nothing, when the sizes disagree.
  bool skinMatrices(std::span<const Transform> pose, std::span<glm::mat4> out) const;

private:
  void measureSurfaceReach();

  struct Level {
    IndexRange body, leftHand, rightHand;
  };
  std::vector<SkinnedVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  std::array<Level, 2> levels_; ///< by Detail
  IndexRange skeleton_;
  std::vector<ShadowCapsule> shadowCapsules_;
  std::vector<glm::dmat4> inverseBind_;
  std::vector<float> surfaceReach_;
  BindPositions bind_;
  BodyFrame frame_;
  Landmarks landmarks_;
};

} // namespace twh::render
