#include "render/CharacterMesh.h"

#include "render/BodyParts.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numeric>
#include <string>

namespace twh::render {
namespace {

/// Distance from p to the segment [a, b].
float segmentDistance(glm::vec3 p, glm::vec3 a, glm::vec3 b) {
  const glm::vec3 ab = b - a;
  const float len2 = glm::dot(ab, ab);
  const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, ab) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + ab * t));
}

/// Which bones may pull on a vertex of each bone's pieces: the bone itself, the nearest
/// ancestor that carries geometry and the nearest descendants that do. Axes are the
/// bones' piece axes, against which distances are measured.
struct BoneNeighbourhood {
  std::vector<std::vector<std::pair<glm::vec3, glm::vec3>>> axes;
  std::vector<std::vector<int>> candidates;
};

BoneNeighbourhood neighbourhood(const Skeleton& skeleton, const std::vector<SegmentShape>& shapes) {
  const std::size_t n = skeleton.jointCount();
  BoneNeighbourhood out;
  out.axes.resize(n);
  out.candidates.resize(n);
  for (const SegmentShape& shape : shapes)
    out.axes[std::size_t(shape.bone)].emplace_back(shape.start, shape.end);
  auto carries = [&](int j) { return !out.axes[std::size_t(j)].empty(); };
  for (std::size_t j = 0; j < n; ++j) {
    if (!carries(int(j))) continue;
    std::vector<int>& list = out.candidates[j];
    list.push_back(int(j));
    int parent = skeleton.parents[j];
    while (parent >= 0 && !carries(parent))
      parent = skeleton.parents[std::size_t(parent)];
    if (parent >= 0) list.push_back(parent);
    std::vector<int> pending = skeleton.children(int(j));
    while (!pending.empty()) {
      const int c = pending.back();
      pending.pop_back();
      if (carries(c)) {
        list.push_back(c);
        continue;
      }
      for (int grandchild : skeleton.children(c))
        pending.push_back(grandchild);
    }
  }
  return out;
}

/// Weights 1 / d^4 over the candidate bones (d the distance to the bone's axes, at least
/// `minDistance`), the four largest kept and normalised.
void skinWeights(SkinnedVertex& vertex, int bone, const BoneNeighbourhood& hood,
                 float minDistance) {
  std::vector<std::pair<float, int>> scored;
  for (int candidate : hood.candidates[std::size_t(bone)]) {
    float d = 1e30f;
    for (const auto& [a, b] : hood.axes[std::size_t(candidate)])
      d = std::min(d, segmentDistance(vertex.position, a, b));
    d = std::max(d, minDistance);
    scored.emplace_back(1.0f / (d * d * d * d), candidate);
  }
  std::sort(scored.begin(), scored.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  scored.resize(std::min<std::size_t>(scored.size(), 4));
  float total = 0.0f;
  for (const auto& entry : scored)
    total += entry.first;
  for (std::size_t k = 0; k < 4; ++k) {
    vertex.bones[k] = k < scored.size() ? std::uint8_t(scored[k].second) : std::uint8_t(bone);
    vertex.weights[k] = k < scored.size() ? scored[k].first / total : 0.0f;
  }
}

/// Tessellates shapes into the mesh; `smooth` blends weights between neighbouring bones,
/// otherwise each piece follows its own bone rigidly.
IndexRange appendShapes(const std::vector<SegmentShape>& shapes, bool smooth,
                        const BoneNeighbourhood& hood, float minDistance,
                        std::vector<SkinnedVertex>& vertices, std::vector<std::uint32_t>& indices) {
  IndexRange range{std::uint32_t(indices.size()), 0};
  std::vector<glm::vec3> positions, normals;
  std::vector<unsigned> local;
  for (const SegmentShape& shape : shapes) {
    positions.clear();
    normals.clear();
    local.clear();
    tessellateSegment(shape, positions, normals, local);
    const auto base = std::uint32_t(vertices.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
      SkinnedVertex vertex;
      vertex.position = positions[i];
      vertex.normal = normals[i];
      if (smooth) {
        skinWeights(vertex, shape.bone, hood, minDistance);
      } else {
        vertex.bones = {std::uint8_t(shape.bone), 0, 0, 0};
        vertex.weights = {1.0f, 0.0f, 0.0f, 0.0f};
      }
      vertices.push_back(vertex);
    }
    for (unsigned index : local)
      indices.push_back(base + index);
  }
  range.count = std::uint32_t(indices.size()) - range.first;
  return range;
}

Landmarks findLandmarks(const SkeletonRoles& roles) {
  Landmarks landmarks;
  landmarks.hips = std::max(roles.pelvis, 0);
  for (std::size_t side : {kLeft, kRight}) {
    std::vector<int>& hand = side == kLeft ? landmarks.leftHand : landmarks.rightHand;
    if (roles.hands[side] < 0) continue;
    hand.push_back(roles.hands[side]);
    for (const auto& finger : roles.fingers[side])
      hand.insert(hand.end(), finger.begin(), finger.end());
    landmarks.hands[side] = {roles.hands[side], roles.fingers[side]};
  }
  return landmarks;
}

} // namespace

Result<std::shared_ptr<const CharacterMesh>>
CharacterMesh::build(const Skeleton& skeleton, const SkeletonRoles& roles, double floor) {
  if (skeleton.jointCount() == 0) return Error{"", 0, "the skeleton has no joints"};
  if (skeleton.jointCount() > kMaxBones)
    return Error{"", 0,
                 "the skeleton has " + std::to_string(skeleton.jointCount()) +
                     " joints; the renderer draws at most " + std::to_string(kMaxBones)};
  auto mesh = std::make_shared<CharacterMesh>();
  mesh->bind_ = bindPositions(skeleton);
  mesh->frame_ = bodyFrame(skeleton, roles, mesh->bind_, floor);
  mesh->landmarks_ = findLandmarks(roles);
  for (const glm::vec3& p : mesh->bind_.joints)
    mesh->inverseBind_.push_back(glm::translate(glm::dmat4(1.0), -glm::dvec3(p)));

  const std::vector<SegmentShape> body = bodyShapes(skeleton, roles, mesh->bind_, mesh->frame_);
  std::vector<SegmentShape> trunk, left, right;
  for (const SegmentShape& shape : body) {
    (shape.hand == HandSide::Left    ? left
     : shape.hand == HandSide::Right ? right
                                     : trunk)
        .push_back(shape);
    if (shape.hand == HandSide::None)
      mesh->shadowCapsules_.push_back({shape.bone, shape.start, shape.end,
                                       0.25f * (shape.startRadius.x + shape.startRadius.y +
                                                shape.endRadius.x + shape.endRadius.y)});
  }
  const BoneNeighbourhood hood = neighbourhood(skeleton, body);
  const float minDistance = 0.05f * mesh->frame_.unit;
  auto& vertices = mesh->vertices_;
  auto& indices = mesh->indices_;
  for (Detail detail : {Detail::Full, Detail::Coarse}) {
    // Coarse: half the vertices around the trunk's pieces, a third around the hands'
    // (a finger is a few pixels wide where the body is under kCoarseBelowPixels tall), and
    // caps of as few as 2 rings.
    if (detail == Detail::Coarse) {
      for (SegmentShape& shape : trunk)
        shape.around = std::max(6, shape.around / 2);
      for (auto* shapes : {&left, &right})
        for (SegmentShape& shape : *shapes)
          shape.around = std::max(5, shape.around / 3);
      for (auto* shapes : {&trunk, &left, &right})
        for (SegmentShape& shape : *shapes)
          shape.fewestCapRings = 2;
    }
    Level& level = mesh->levels_[int(detail)];
    const IndexRange trunkRange = appendShapes(trunk, true, hood, minDistance, vertices, indices);
    level.leftHand = appendShapes(left, true, hood, minDistance, vertices, indices);
    level.rightHand = appendShapes(right, true, hood, minDistance, vertices, indices);
    level.body = {trunkRange.first,
                  trunkRange.count + level.leftHand.count + level.rightHand.count};
  }
  mesh->skeleton_ = appendShapes(skeletonShapes(skeleton, roles, mesh->bind_, mesh->frame_), false,
                                 hood, minDistance, vertices, indices);
  mesh->measureSurfaceReach();
  return std::shared_ptr<const CharacterMesh>(std::move(mesh));
}

Result<std::shared_ptr<const CharacterMesh>> CharacterMesh::build(const Skeleton& skeleton,
                                                                  const SkeletonRoles& roles,
                                                                  double floor,
                                                                  const ImportedBody& body) {
  if (body.modelToBind.size() != skeleton.jointCount())
    return Error{"", 0,
                 "the imported body maps " + std::to_string(body.modelToBind.size()) +
                     " joints; the skeleton has " + std::to_string(skeleton.jointCount())};
  for (const SkinnedVertex& vertex : body.vertices)
    for (std::uint8_t bone : vertex.bones)
      if (bone >= skeleton.jointCount())
        return Error{"", 0,
                     "an imported vertex names joint " + std::to_string(bone) + " of " +
                         std::to_string(skeleton.jointCount())};
  for (std::uint32_t index : body.indices)
    if (index >= body.vertices.size())
      return Error{"", 0,
                   "an imported triangle names vertex " + std::to_string(index) + " of " +
                       std::to_string(body.vertices.size())};
  auto generated = build(skeleton, roles, floor);
  if (!generated) return generated.error();
  auto mesh = std::make_shared<CharacterMesh>(*generated.value());
  std::vector<glm::dmat4> bindToModel;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    bindToModel.push_back(glm::inverse(body.modelToBind[j]));
    mesh->inverseBind_[j] =
        glm::translate(glm::dmat4(1.0), -glm::dvec3(mesh->bind_.joints[j])) * body.modelToBind[j];
  }
  // The skeleton view and the shadow casters follow their joints rigidly: carry them from
  // the bind pose into the model's space, where the new inverse binds expect them.
  const std::vector<SkinnedVertex> generatedVertices = std::move(mesh->vertices_);
  const std::vector<std::uint32_t> generatedIndices = std::move(mesh->indices_);
  const IndexRange skeletonRange = mesh->skeleton_;
  std::uint32_t firstBoneVertex = std::uint32_t(generatedVertices.size());
  for (std::uint32_t i = skeletonRange.first; i < skeletonRange.first + skeletonRange.count; ++i)
    firstBoneVertex = std::min(firstBoneVertex, generatedIndices[i]);

  mesh->vertices_ = body.vertices;
  std::vector<std::uint32_t> trunk, left, right;
  std::vector<char> side(skeleton.jointCount(), 0);
  for (int j : mesh->landmarks_.leftHand)
    side[std::size_t(j)] = 'l';
  for (int j : mesh->landmarks_.rightHand)
    side[std::size_t(j)] = 'r';
  for (std::size_t t = 0; t + 2 < body.indices.size(); t += 3) {
    const SkinnedVertex& first = body.vertices[body.indices[t]];
    const auto strongest = std::max_element(first.weights.begin(), first.weights.end());
    const char hand = side[first.bones[std::size_t(strongest - first.weights.begin())]];
    auto& list = hand == 'l' ? left : hand == 'r' ? right : trunk;
    list.insert(list.end(), body.indices.begin() + std::ptrdiff_t(t),
                body.indices.begin() + std::ptrdiff_t(t + 3));
  }
  auto& indices = mesh->indices_;
  indices = trunk;
  Level imported;
  imported.leftHand = {std::uint32_t(indices.size()), std::uint32_t(left.size())};
  indices.insert(indices.end(), left.begin(), left.end());
  imported.rightHand = {std::uint32_t(indices.size()), std::uint32_t(right.size())};
  indices.insert(indices.end(), right.begin(), right.end());
  imported.body = {0, std::uint32_t(indices.size())};
  mesh->levels_ = {imported, imported};

  const auto boneBase = std::uint32_t(mesh->vertices_.size());
  for (std::size_t v = firstBoneVertex; v < generatedVertices.size(); ++v) {
    SkinnedVertex vertex = generatedVertices[v];
    const glm::dmat4& toModel = bindToModel[vertex.bones[0]];
    vertex.position = glm::vec3(toModel * glm::dvec4(glm::dvec3(vertex.position), 1.0));
    vertex.normal = glm::normalize(glm::vec3(glm::dmat3(toModel) * glm::dvec3(vertex.normal)));
    mesh->vertices_.push_back(vertex);
  }
  mesh->skeleton_ = {std::uint32_t(indices.size()), skeletonRange.count};
  for (std::uint32_t i = skeletonRange.first; i < skeletonRange.first + skeletonRange.count; ++i)
    indices.push_back(generatedIndices[i] - firstBoneVertex + boneBase);
  for (ShadowCapsule& capsule : mesh->shadowCapsules_) {
    const glm::dmat4& toModel = bindToModel[std::size_t(capsule.bone)];
    capsule.a = glm::vec3(toModel * glm::dvec4(glm::dvec3(capsule.a), 1.0));
    capsule.b = glm::vec3(toModel * glm::dvec4(glm::dvec3(capsule.b), 1.0));
    capsule.radius *= float(1.0 / glm::length(glm::dvec3(toModel[0])));
  }
  mesh->measureSurfaceReach();
  return std::shared_ptr<const CharacterMesh>(std::move(mesh));
}

void CharacterMesh::measureSurfaceReach() {
  surfaceReach_.assign(jointCount(), 0.0f);
  for (const SkinnedVertex& vertex : vertices_) {
    const auto strongest = std::max_element(vertex.weights.begin(), vertex.weights.end());
    const std::size_t joint = vertex.bones[std::size_t(strongest - vertex.weights.begin())];
    // At the bind pose joint j's world transform is a translation to it, so its inverse
    // bind takes a vertex to its offset from the joint.
    const glm::dvec4 offset = inverseBind_[joint] * glm::dvec4(glm::dvec3(vertex.position), 1.0);
    surfaceReach_[joint] = std::max(surfaceReach_[joint], float(glm::length(glm::dvec3(offset))));
  }
}

bool CharacterMesh::skinMatrices(std::span<const Transform> pose, std::span<glm::mat4> out) const {
  if (pose.size() != inverseBind_.size() || out.size() != inverseBind_.size()) return false;
  for (std::size_t j = 0; j < pose.size(); ++j) {
    const glm::dmat4 world =
        glm::translate(glm::dmat4(1.0), pose[j].translation) * glm::mat4_cast(pose[j].rotation);
    out[j] = glm::mat4(world * inverseBind_[j]);
  }
  return true;
}

} // namespace twh::render
