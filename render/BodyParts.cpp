#include "render/BodyParts.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <utility>

namespace twh::render {

BodyPart classifyJoint(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  // Order matters: "forearm" before "arm", "upleg" before "leg", "wrist_twist" before "wrist".
  static const std::array<std::pair<const char*, BodyPart>, 35> kKeywords = {{
      {"world", BodyPart::Skipped},     {"eye", BodyPart::Skipped},
      {"jaw", BodyPart::Skipped},       {"tongue", BodyPart::Skipped},
      {"teeth", BodyPart::Skipped},     {"navel", BodyPart::Skipped},
      {"delt", BodyPart::Skipped},      {"thumb", BodyPart::Thumb},
      {"index", BodyPart::Index},       {"middle", BodyPart::Middle},
      {"ring", BodyPart::Ring},         {"pinky", BodyPart::Pinky},
      {"little", BodyPart::Pinky},      {"head", BodyPart::Head},
      {"neck", BodyPart::Neck},         {"spine", BodyPart::Spine},
      {"chest", BodyPart::Spine},       {"hip", BodyPart::Hips},
      {"pelvis", BodyPart::Hips},       {"root", BodyPart::Hips},
      {"shoulder", BodyPart::Shoulder}, {"clavicle", BodyPart::Shoulder},
      {"collar", BodyPart::Shoulder},   {"scap", BodyPart::Shoulder},
      {"forearm", BodyPart::Forearm},   {"wrist_twist", BodyPart::Wrist},
      {"wrist", BodyPart::Hand},        {"hand", BodyPart::Hand},
      {"upleg", BodyPart::Thigh},       {"thigh", BodyPart::Thigh},
      {"upperleg", BodyPart::Thigh},    {"toe", BodyPart::Toe},
      {"foot", BodyPart::Foot},         {"ankle", BodyPart::Foot},
      {"arm", BodyPart::UpperArm},
  }};
  for (const auto& [keyword, part] : kKeywords)
    if (lower.find(keyword) != std::string::npos) return part;
  for (const char* shin : {"leg", "shin", "calf", "knee"})
    if (lower.find(shin) != std::string::npos) return BodyPart::Shin;
  return BodyPart::Other;
}

} // namespace twh::render
