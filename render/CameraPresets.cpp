#include "render/CameraPresets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <utility>

namespace twh::render {
namespace {

constexpr std::array<std::pair<std::string_view, CameraPreset>, 5> kNames = {{
    {"front", CameraPreset::Front},
    {"side", CameraPreset::Side},
    {"top", CameraPreset::Top},
    {"hands", CameraPreset::Hands},
    {"follow", CameraPreset::Follow},
}};

struct Box {
  glm::vec3 low{1e30f};
  glm::vec3 high{-1e30f};
  void add(glm::vec3 p) { low = glm::min(low, p), high = glm::max(high, p); }
  bool empty() const { return low.x > high.x; }
  glm::vec3 centre() const { return 0.5f * (low + high); }
  glm::vec3 size() const { return high - low; }
};

bool drawable(const SceneCharacter& character) {
  return character.mesh && character.pose.size() == character.mesh->jointCount();
}

/// Yaw of a camera placed in front of the first character (facing of its hips).
float facingYaw(const SceneCharacter& character) {
  const glm::vec3 forward(character.pose[std::size_t(character.mesh->landmarks().hips)].rotation *
                          glm::dvec3(character.mesh->frame().forward));
  if (std::abs(forward.x) + std::abs(forward.z) < 1e-6f) return 0.0f;
  return glm::degrees(std::atan2(forward.x, forward.z));
}

/// Distance at which a box of half-extent `half` (width, height) fits the view with a margin.
float fitDistance(glm::vec2 half, float fovY, float aspect, float margin) {
  const float t = std::tan(glm::radians(fovY) * 0.5f);
  return margin * std::max(half.y / t, half.x / (t * aspect));
}

} // namespace

std::optional<CameraPreset> parseCameraPreset(std::string_view name) {
  for (const auto& [text, preset] : kNames)
    if (text == name) return preset;
  return std::nullopt;
}

std::string_view cameraPresetName(CameraPreset preset) {
  for (const auto& [text, value] : kNames)
    if (value == preset) return text;
  return "front";
}

Camera presetCamera(CameraPreset preset, const Scene& scene, float aspect) {
  Camera camera;
  const SceneCharacter* first = nullptr;
  Box body, hands;
  float unit = 1.0f;
  for (const SceneCharacter& character : scene.characters) {
    if (!drawable(character)) continue;
    if (!first) first = &character, unit = character.mesh->frame().unit;
    for (const Transform& joint : character.pose)
      body.add(glm::vec3(joint.translation));
    for (const auto* hand :
         {&character.mesh->landmarks().leftHand, &character.mesh->landmarks().rightHand})
      for (int j : *hand)
        hands.add(glm::vec3(character.pose[std::size_t(j)].translation));
  }
  if (!first) return camera;
  const float margin = 12.0f * unit; // flesh around the joints
  body.low -= glm::vec3(margin, 0.0f, margin), body.high += glm::vec3(margin);
  body.low.y = std::min(body.low.y, first->mesh->frame().floor);
  const float yaw = facingYaw(*first);
  const glm::vec3 size = body.size();
  const float across = std::max(size.x, size.z); // the body may turn: fit either extent
  camera.yaw = yaw;
  camera.target = body.centre();
  switch (preset) {
  case CameraPreset::Front:
  case CameraPreset::Side:
    if (preset == CameraPreset::Side) camera.yaw = std::fmod(yaw + 90.0f, 360.0f);
    camera.pitch = 5.0f;
    camera.distance =
        fitDistance({0.5f * across, 0.5f * size.y}, camera.fovY, aspect, 1.08f) + 0.5f * across;
    break;
  case CameraPreset::Top:
    camera.pitch = 89.0f;
    camera.distance =
        fitDistance({0.5f * across, 0.5f * across}, camera.fovY, aspect, 1.15f) + 0.5f * size.y;
    break;
  case CameraPreset::Hands: {
    if (hands.empty()) hands = body;
    const glm::vec3 handSize = hands.size() + glm::vec3(6.0f * unit);
    const float handAcross = std::max(handSize.x, handSize.z);
    camera.target = hands.centre();
    camera.pitch = 20.0f;
    camera.distance =
        fitDistance({0.5f * handAcross, 0.5f * std::max(handSize.y, 0.4f * handAcross)},
                    camera.fovY, aspect, 1.1f) +
        0.5f * handAcross;
    break;
  }
  case CameraPreset::Follow: {
    const glm::vec3 hips(first->pose[std::size_t(first->mesh->landmarks().hips)].translation);
    const float height = 172.0f * unit + margin;
    const glm::vec3 bindForward = first->mesh->frame().forward;
    camera.yaw = glm::degrees(std::atan2(bindForward.x, bindForward.z));
    camera.pitch = 5.0f;
    camera.target = {hips.x, first->mesh->frame().floor + 0.5f * height, hips.z};
    camera.distance = fitDistance({0.5f * height, 0.5f * height}, camera.fovY, aspect, 1.1f);
    break;
  }
  }
  return camera;
}

} // namespace twh::render
