#pragma once

#include "core/Error.h"
#include "core/motion/Skeleton.h"
#include "render/CharacterMesh.h"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace twh::render {

/// A joint name reduced for matching across naming schemes: the text after the last ':'
/// or '|' (a namespace such as "mixamorig:" or an FBX path), in lower case, letters and
/// digits only, without a leading "mixamorig". "mixamorig:Left_Arm" -> "leftarm".
std::string jointNameKey(std::string_view name);

/// Loads a skinned character model with Assimp (glTF, FBX, COLLADA, anything Assimp reads
/// with a skin) and binds it to the skeleton by joint names: each skeleton joint takes the
/// model bone of exactly its name, else of its name in another letter case, else of the
/// same jointNameKey. Vertices of bones that bind to no joint follow their nearest bound
/// ancestor bone. The model's bind pose is retargeted onto the skeleton's: scaled to its
/// size, turned to face the same way (up from hips to head, across from left to right
/// thigh or arm) and each bone of a chain swung onto the skeleton's bone direction (rest-
/// pose offsets). Refuses, naming the file and the joints, a model that binds none of the
/// skeleton's joints of a part of the body (hips, head, and on each side upper arm,
/// forearm, hand, thigh and shin, those the skeleton has, by their roles); refuses a file
/// without a skinned mesh. The character stands on `floor` (groundHeight of its take).
Result<std::shared_ptr<const CharacterMesh>> importCharacter(const std::filesystem::path& file,
                                                             const Skeleton& skeleton,
                                                             const SkeletonRoles& roles,
                                                             double floor);

} // namespace twh::render
