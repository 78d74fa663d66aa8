#include "render/ImportedCharacter.h"

#include "render/BodyParts.h"
#include "render/BodyShapes.h"

#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cctype>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>

namespace twh::render {
namespace {

constexpr unsigned kImportSteps = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_GenSmoothNormals | aiProcess_LimitBoneWeights |
                                  aiProcess_SortByPType;

/// Body parts every character must bind, when the skeleton has them.
constexpr BodyPart kRequiredParts[] = {BodyPart::Hips,    BodyPart::Head, BodyPart::UpperArm,
                                       BodyPart::Forearm, BodyPart::Hand, BodyPart::Thigh,
                                       BodyPart::Shin};

glm::dmat4 toGlm(const aiMatrix4x4& m) {
  glm::dmat4 out(1.0);
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column)
      out[column][row] = m[unsigned(row)][unsigned(column)];
  return out;
}

glm::dmat4 globalTransform(const aiNode* node) {
  glm::dmat4 transform(1.0);
  for (; node; node = node->mParent)
    transform = toGlm(node->mTransformation) * transform;
  return transform;
}

void collectMeshNodes(const aiNode* node, std::vector<std::pair<const aiNode*, unsigned>>& out) {
  for (unsigned i = 0; i < node->mNumMeshes; ++i)
    out.emplace_back(node, node->mMeshes[i]);
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    collectMeshNodes(node->mChildren[i], out);
}

std::string lowerCase(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// The rotation taking the direction `from` onto `to` by the shortest arc.
glm::dmat3 shortestArc(glm::dvec3 from, glm::dvec3 to) {
  if (glm::length(from) < 1e-12 || glm::length(to) < 1e-12) return glm::dmat3(1.0);
  from = glm::normalize(from);
  to = glm::normalize(to);
  glm::dvec3 axis = glm::cross(from, to);
  const double sine = glm::length(axis), cosine = glm::dot(from, to);
  if (sine < 1e-9) {
    if (cosine > 0.0) return glm::dmat3(1.0);
    axis = glm::cross(from, std::abs(from.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1));
    return glm::mat3_cast(glm::angleAxis(glm::pi<double>(), glm::normalize(axis)));
  }
  return glm::mat3_cast(glm::angleAxis(std::atan2(sine, cosine), axis / sine));
}

/// An orthonormal frame whose first axis is `up` and second `across` made perpendicular
/// to it; false when they are (nearly) parallel.
bool frameOf(glm::dvec3 up, glm::dvec3 across, glm::dmat3& out) {
  if (glm::length(up) < 1e-12) return false;
  const glm::dvec3 first = glm::normalize(up);
  const glm::dvec3 side = across - first * glm::dot(across, first);
  if (glm::length(side) < 1e-6 * glm::length(across) || glm::length(side) < 1e-12) return false;
  const glm::dvec3 second = glm::normalize(side);
  out = glm::dmat3(first, second, glm::cross(first, second));
  return true;
}

/// The model's bones: names and bind-pose positions in the model's (scene) space.
struct ModelBones {
  std::vector<std::string> names;
  std::vector<glm::dvec3> positions;
  std::map<std::string, std::size_t> index;

  std::size_t add(const std::string& name, glm::dvec3 position) {
    const auto [it, added] = index.emplace(name, names.size());
    if (added) names.push_back(name), positions.push_back(position);
    return it->second;
  }
};

/// The model bone each skeleton joint binds to (-1: none): exact name, else any letter
/// case, else the same jointNameKey; each bone binds once.
std::vector<int> bindJoints(const Skeleton& skeleton, const ModelBones& bones) {
  std::vector<int> bound(skeleton.jointCount(), -1);
  std::vector<bool> taken(bones.names.size(), false);
  const std::vector<std::function<std::string(std::string_view)>> stages = {
      [](std::string_view name) { return std::string(name); }, lowerCase, jointNameKey};
  for (const auto& stage : stages) {
    std::map<std::string, std::size_t> byKey;
    for (std::size_t b = 0; b < bones.names.size(); ++b)
      if (!taken[b]) byKey.emplace(stage(bones.names[b]), b);
    for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
      if (bound[j] >= 0) continue;
      const std::string key = stage(skeleton.names[j]);
      const auto it = byKey.find(key);
      if (key.empty() || it == byKey.end() || taken[it->second]) continue;
      bound[j] = int(it->second);
      taken[it->second] = true;
    }
  }
  return bound;
}

std::string listNames(const std::vector<std::string>& names, std::size_t most) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < most; ++i)
    out += (i ? ", " : "") + names[i];
  if (names.size() > most) out += ", ... (" + std::to_string(names.size()) + " in all)";
  return out;
}

/// The body's joints no bone binds to: for each required part (and side, for limbs) of the
/// skeleton, the names of its joints ("b_l_arm or b_l_arm_twist") when none of them binds.
std::vector<std::string> missingBodyJoints(const Skeleton& skeleton, const SkeletonRoles& roles,
                                           const std::vector<int>& boneOfJoint) {
  const std::vector<BodyPart> parts = bodyParts(skeleton, roles);
  std::map<std::pair<BodyPart, BodySide>, std::vector<std::size_t>> groups;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const BodyPart part = parts[j];
    if (std::find(std::begin(kRequiredParts), std::end(kRequiredParts), part) ==
        std::end(kRequiredParts))
      continue;
    const bool limb = part != BodyPart::Hips && part != BodyPart::Head;
    groups[{part, limb ? roles.joints[j].side : BodySide::Center}].push_back(j);
  }
  std::vector<std::string> missing;
  for (const auto& [key, joints] : groups) {
    if (std::any_of(joints.begin(), joints.end(),
                    [&](std::size_t j) { return boneOfJoint[j] >= 0; }))
      continue;
    std::string names;
    for (std::size_t j : joints)
      names += (names.empty() ? "" : " or ") + skeleton.names[j];
    missing.push_back(names);
  }
  return missing;
}

/// The joint a model node's vertices follow: its own bone's joint, else its nearest
/// ancestor's; -1 when none binds.
int jointOfNode(const aiNode* node, const ModelBones& bones, const std::vector<int>& jointOfBone) {
  for (; node; node = node->mParent) {
    const auto it = bones.index.find(node->mName.C_Str());
    if (it != bones.index.end() && jointOfBone[it->second] >= 0) return jointOfBone[it->second];
  }
  return -1;
}

/// For each skeleton joint, the map from the model's space to the skeleton's bind pose
/// (see importCharacter's retargeting).
std::vector<glm::dmat4> retarget(const Skeleton& skeleton, const SkeletonRoles& roles,
                                 const ModelBones& bones, const std::vector<int>& boneOfJoint,
                                 int root) {
  const BindPositions bind = bindPositions(skeleton);
  const BodyFrame frame = bodyFrame(skeleton, roles, bind, 0.0);
  const std::vector<BodyPart> parts = bodyParts(skeleton, roles);
  const std::size_t n = skeleton.jointCount();
  auto model = [&](std::size_t j) { return bones.positions[std::size_t(boneOfJoint[j])]; };
  auto target = [&](std::size_t j) { return glm::dvec3(bind.joints[j]); };
  std::vector<std::size_t> bound;
  for (std::size_t j = 0; j < n; ++j)
    if (boneOfJoint[j] >= 0) bound.push_back(j);

  glm::dvec3 modelCentre(0.0), targetCentre(0.0);
  for (std::size_t j : bound)
    modelCentre += model(j), targetCentre += target(j);
  modelCentre /= double(bound.size());
  targetCentre /= double(bound.size());
  double modelSpread = 0.0, targetSpread = 0.0;
  for (std::size_t j : bound) {
    modelSpread += glm::dot(model(j) - modelCentre, model(j) - modelCentre);
    targetSpread += glm::dot(target(j) - targetCentre, target(j) - targetCentre);
  }
  const double scale = modelSpread > 1e-18 ? std::sqrt(targetSpread / modelSpread) : 1.0;

  // Facing: up from the root to the head (or the farthest bound joint), across from the
  // left to the right thigh (or upper arm, or shoulder).
  const auto r = std::size_t(root);
  std::size_t top = r;
  for (std::size_t j : bound)
    if (parts[j] == BodyPart::Head ||
        (parts[top] != BodyPart::Head &&
         glm::length(target(j) - target(r)) > glm::length(target(top) - target(r))))
      top = j;
  glm::dmat3 facing = shortestArc(model(top) - model(r), target(top) - target(r));
  for (BodyPart part : {BodyPart::Thigh, BodyPart::UpperArm, BodyPart::Shoulder}) {
    std::vector<std::size_t> pair;
    for (std::size_t j : bound)
      if (parts[j] == part) pair.push_back(j);
    if (pair.size() != 2) continue;
    const glm::dvec3 left(frame.left);
    if (glm::dot(target(pair[0]) - target(r), left) < glm::dot(target(pair[1]) - target(r), left))
      std::swap(pair[0], pair[1]);
    glm::dmat3 modelFrame, targetFrame;
    if (frameOf(model(top) - model(r), model(pair[0]) - model(pair[1]), modelFrame) &&
        frameOf(target(top) - target(r), target(pair[0]) - target(pair[1]), targetFrame)) {
      facing = targetFrame * glm::transpose(modelFrame);
      break;
    }
  }

  // Each joint of a chain (one bound child) swings its bone onto the skeleton's; other
  // joints keep their nearest bound ancestor's turn.
  std::vector<glm::dmat3> turn(n, facing);
  for (std::size_t j = 0; j < n; ++j) {
    int ancestor = skeleton.parents[j];
    while (ancestor >= 0 && boneOfJoint[std::size_t(ancestor)] < 0)
      ancestor = skeleton.parents[std::size_t(ancestor)];
    const glm::dmat3 inherited = ancestor >= 0 ? turn[std::size_t(ancestor)] : facing;
    if (boneOfJoint[j] < 0) {
      turn[j] = inherited;
      continue;
    }
    std::vector<std::size_t> children;
    std::vector<int> pending = skeleton.children(int(j));
    while (!pending.empty()) {
      const auto c = std::size_t(pending.back());
      pending.pop_back();
      if (boneOfJoint[c] >= 0)
        children.push_back(c);
      else
        for (int grandchild : skeleton.children(int(c)))
          pending.push_back(grandchild);
    }
    turn[j] = children.size() == 1 ? shortestArc(facing * (model(children[0]) - model(j)),
                                                 target(children[0]) - target(j)) *
                                         facing
                                   : inherited;
  }

  std::vector<glm::dmat4> modelToBind(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::size_t carrier = j;
    while (boneOfJoint[carrier] < 0 && skeleton.parents[carrier] >= 0)
      carrier = std::size_t(skeleton.parents[carrier]);
    if (boneOfJoint[carrier] < 0) carrier = r;
    modelToBind[j] = glm::translate(glm::dmat4(1.0), target(carrier)) * glm::dmat4(turn[carrier]) *
                     glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
                     glm::translate(glm::dmat4(1.0), -model(carrier));
  }
  return modelToBind;
}

/// Keeps the four largest weights of a vertex, normalised; none: the root, fully.
void setWeights(SkinnedVertex& vertex, std::vector<std::pair<float, int>> weights, int root) {
  std::sort(weights.begin(), weights.end(), [](auto& a, auto& b) { return a.first > b.first; });
  weights.resize(std::min<std::size_t>(weights.size(), 4));
  float total = 0.0f;
  for (const auto& [weight, joint] : weights)
    total += weight;
  if (total <= 0.0f) weights = {{1.0f, root}}, total = 1.0f;
  for (std::size_t k = 0; k < 4; ++k) {
    vertex.bones[k] = std::uint8_t(k < weights.size() ? weights[k].second : root);
    vertex.weights[k] = k < weights.size() ? weights[k].first / total : 0.0f;
  }
}

} // namespace

std::string jointNameKey(std::string_view name) {
  const auto cut = name.find_last_of(":|");
  if (cut != std::string_view::npos) name.remove_prefix(cut + 1);
  std::string key;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      key += char(std::tolower(static_cast<unsigned char>(c)));
  constexpr std::string_view kMixamo = "mixamorig";
  if (key.size() > kMixamo.size() && key.compare(0, kMixamo.size(), kMixamo) == 0)
    key.erase(0, kMixamo.size());
  return key;
}

Result<std::shared_ptr<const CharacterMesh>> importCharacter(const std::filesystem::path& file,
                                                             const Skeleton& skeleton,
                                                             const SkeletonRoles& roles,
                                                             double floor) {
  const std::string where = file.string();
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(where, kImportSteps);
  if (!scene || !scene->mRootNode)
    return Error{where, 0, std::string("Assimp could not read it: ") + importer.GetErrorString()};
  std::vector<std::pair<const aiNode*, unsigned>> meshNodes;
  collectMeshNodes(scene->mRootNode, meshNodes);

  ModelBones bones;
  for (const auto& [node, m] : meshNodes) {
    const aiMesh& mesh = *scene->mMeshes[m];
    const glm::dmat4 meshToModel = globalTransform(node);
    for (unsigned b = 0; b < mesh.mNumBones; ++b)
      bones.add(mesh.mBones[b]->mName.C_Str(),
                glm::dvec3((meshToModel * glm::inverse(toGlm(mesh.mBones[b]->mOffsetMatrix)))[3]));
  }
  if (bones.names.empty())
    return Error{where, 0,
                 "has no skinned mesh: a character model needs a mesh bound to named bones"};

  const std::vector<int> boneOfJoint = bindJoints(skeleton, bones);
  std::size_t boundCount = 0;
  int root = -1;
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    if (boneOfJoint[j] >= 0 && boundCount++ == 0) root = int(j);
  const std::vector<std::string> missing = missingBodyJoints(skeleton, roles, boneOfJoint);
  if (!missing.empty() || boundCount == 0)
    return Error{where, 0,
                 "binds " + std::to_string(boundCount) + " of the skeleton's " +
                     std::to_string(skeleton.jointCount()) +
                     " joints (by name: exact, any case, or without a prefix such as "
                     "\"mixamorig:\"); no bone for " +
                     (missing.empty() ? std::string("any joint") : listNames(missing, 12)) +
                     "; the model's bones are " + listNames(bones.names, 12)};

  std::vector<int> jointOfBone(bones.names.size(), -1);
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    if (boneOfJoint[j] >= 0) jointOfBone[std::size_t(boneOfJoint[j])] = int(j);
  // Bones of no joint pass their vertices to their nearest ancestor bone that has one.
  std::vector<int> carrierOfBone(bones.names.size(), root);
  for (std::size_t b = 0; b < bones.names.size(); ++b) {
    const int joint =
        jointOfNode(scene->mRootNode->FindNode(bones.names[b].c_str()), bones, jointOfBone);
    if (joint >= 0) carrierOfBone[b] = joint;
  }

  ImportedBody body;
  for (const auto& [node, m] : meshNodes) {
    const aiMesh& mesh = *scene->mMeshes[m];
    if (!mesh.HasPositions()) continue;
    const glm::dmat4 meshToModel = globalTransform(node);
    const glm::dmat3 normalToModel = glm::transpose(glm::inverse(glm::dmat3(meshToModel)));
    std::vector<std::vector<std::pair<float, int>>> weights(mesh.mNumVertices);
    const int rigid = jointOfNode(node, bones, jointOfBone);
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
      const aiBone& bone = *mesh.mBones[b];
      const int joint = carrierOfBone[bones.index.at(bone.mName.C_Str())];
      for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        auto& list = weights[bone.mWeights[w].mVertexId];
        const auto same = std::find_if(list.begin(), list.end(),
                                       [&](const auto& entry) { return entry.second == joint; });
        if (same != list.end())
          same->first += bone.mWeights[w].mWeight;
        else
          list.emplace_back(bone.mWeights[w].mWeight, joint);
      }
    }
    const auto base = std::uint32_t(body.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      SkinnedVertex vertex;
      const aiVector3D& p = mesh.mVertices[v];
      vertex.position = glm::vec3(meshToModel * glm::dvec4(p.x, p.y, p.z, 1.0));
      if (mesh.HasNormals()) {
        const aiVector3D& q = mesh.mNormals[v];
        const glm::dvec3 normal = normalToModel * glm::dvec3(q.x, q.y, q.z);
        if (glm::length(normal) > 1e-12) vertex.normal = glm::vec3(glm::normalize(normal));
      }
      setWeights(vertex, std::move(weights[v]), mesh.mNumBones || rigid < 0 ? root : rigid);
      body.vertices.push_back(vertex);
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k)
        body.indices.push_back(base + face.mIndices[k]);
    }
  }
  if (body.indices.empty()) return Error{where, 0, "has no triangles to draw"};
  body.modelToBind = retarget(skeleton, roles, bones, boneOfJoint, root);
  auto mesh = CharacterMesh::build(skeleton, roles, floor, body);
  if (!mesh) return Error{where, 0, mesh.error().message};
  return mesh;
}

} // namespace twh::render
