#include "render/CameraPresets.h"

#include "core/motion/JointRoles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>
#include <utility>

namespace twh::render {
namespace {

constexpr std::array<std::pair<std::string_view, CameraPreset>, 7> kNames = {{
    {"front", CameraPreset::Front},
    {"side", CameraPreset::Side},
    {"top", CameraPreset::Top},
    {"hands", CameraPreset::Hands},
    {"left-hand", CameraPreset::LeftHand},
    {"right-hand", CameraPreset::RightHand},
    {"follow", CameraPreset::Follow},
}};

/// The hand cameras' direction relative to the body: turned this far from straight in
/// front toward the midline, and raised this far. Talking hands are held in front of the
/// body with the palms toward each other or up: from there the camera sees the palm side.
constexpr float kHandYawFromFront = 35.0f;
constexpr float kHandPitch = 25.0f;
/// The hand (wrist to fingertips) spans this fraction of the view, across or up, whichever
/// it reaches first.
constexpr float kHandFill = 0.9f;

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

/// The points a hand camera frames: the wrist, every finger joint, and each fingertip
/// (past the last joint by 0.7 of the last segment, as the End Sites of most files are).
std::vector<glm::vec3> handPoints(const HandLandmarks& hand, const auto& positionOf) {
  std::vector<glm::vec3> points{positionOf(hand.wrist)};
  for (const std::vector<int>& finger : hand.fingers) {
    for (int joint : finger)
      points.push_back(positionOf(joint));
    if (finger.size() >= 2) {
      const glm::vec3 last = positionOf(finger.back());
      points.push_back(last + 0.7f * (last - positionOf(finger[finger.size() - 2])));
    }
  }
  return points;
}

/// The normal of the palm in the bind pose, pointing out of the palm: across the knuckles
/// (index to little finger) crossed with the hand's length, turned to face down, since
/// the bind poses of the field hold the arms out with the palms down.
glm::vec3 bindPalmNormal(const HandLandmarks& hand, const std::vector<glm::vec3>& bind,
                         const BodyFrame& frame) {
  const glm::vec3 wrist = bind[std::size_t(hand.wrist)];
  glm::vec3 knuckles(0.0f);
  for (const auto& finger : hand.fingers)
    knuckles += bind[std::size_t(finger.front())] - wrist;
  const glm::vec3 along = knuckles / float(std::max<std::size_t>(1, hand.fingers.size()));
  // From the first finger after the thumb to the last: across the palm.
  const std::size_t first = hand.fingers.size() >= 3 ? 1 : 0;
  const glm::vec3 across = bind[std::size_t(hand.fingers.back().front())] -
                           bind[std::size_t(hand.fingers[first].front())];
  glm::vec3 normal = glm::cross(across, along);
  if (glm::length(normal) < 1e-6f) return -frame.up;
  normal = glm::normalize(normal);
  return glm::dot(normal, frame.up) > 0.0f ? -normal : normal;
}

/// Yaw and pitch of a camera that looks at its target from `direction` (target to eye).
void lookFrom(Camera& camera, glm::vec3 direction) {
  direction = glm::normalize(direction);
  camera.yaw = glm::degrees(std::atan2(direction.x, direction.z));
  camera.pitch = glm::degrees(std::asin(std::clamp(direction.y, -1.0f, 1.0f)));
}

/// Centres the points in the camera's picture and moves the camera back until they fill
/// kHandFill of it (the camera's direction stays).
void fitPoints(Camera& camera, const std::vector<glm::vec3>& points, float aspect) {
  const glm::mat3 toView(camera.view());
  glm::vec3 low(1e30f), high(-1e30f);
  for (const glm::vec3& p : points) {
    const glm::vec3 q = toView * (p - camera.target);
    low = glm::min(low, q), high = glm::max(high, q);
  }
  const glm::vec3 middle = 0.5f * (low + high);
  camera.target += glm::transpose(toView) * glm::vec3(middle.x, middle.y, 0.0f);
  const glm::vec2 half = 0.5f * glm::vec2(high - low);
  // The nearest points are the depth's half nearer than the middle: they must fit too.
  camera.distance =
      fitDistance(half, camera.fovY, aspect, 1.0f / kHandFill) + 0.5f * (high.z - low.z);
}

Camera handCamera(const SceneCharacter& character, std::size_t side, float aspect,
                  const CameraOptions& options) {
  Camera camera;
  const HandLandmarks& hand = character.mesh->landmarks().hands[side];
  if (hand.wrist < 0 || hand.fingers.empty()) return camera;
  const std::vector<glm::vec3>& bindJoints = character.mesh->bindJoints();
  const auto posedOf = [&](int j) { return glm::vec3(character.pose[std::size_t(j)].translation); };
  const std::vector<glm::vec3> posed = handPoints(hand, posedOf);
  Box box;
  for (const glm::vec3& p : posed)
    box.add(p);
  camera.target = box.centre();
  if (options.stabilised) {
    // The bind pose's rotations are all zero: a joint's world rotation turns bind into pose.
    const glm::quat wristTurn(character.pose[std::size_t(hand.wrist)].rotation);
    lookFrom(camera, wristTurn * bindPalmNormal(hand, bindJoints, character.mesh->frame()));
    glm::vec3 along(0.0f);
    for (const auto& finger : hand.fingers)
      along += bindJoints[std::size_t(finger.front())] - bindJoints[std::size_t(hand.wrist)];
    const glm::vec3 up = glm::mat3(camera.view()) * (wristTurn * along);
    if (std::abs(up.x) + std::abs(up.y) > 1e-6f) camera.roll = glm::degrees(std::atan2(up.x, up.y));
  } else {
    const float turn = side == kLeft ? -kHandYawFromFront : kHandYawFromFront;
    camera.yaw = std::fmod(facingYaw(character) + turn, 360.0f);
    camera.pitch = kHandPitch;
  }
  fitPoints(camera, posed, aspect);
  return camera;
}

} // namespace

bool followsPose(CameraPreset preset) {
  return preset == CameraPreset::Follow || preset == CameraPreset::Hands ||
         preset == CameraPreset::LeftHand || preset == CameraPreset::RightHand;
}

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

Camera presetCamera(CameraPreset preset, const Scene& scene, float aspect,
                    const CameraOptions& options) {
  Camera camera;
  const SceneCharacter* first = nullptr;
  Box body;
  float unit = 1.0f;
  for (const SceneCharacter& character : scene.characters) {
    if (!drawable(character)) continue;
    if (!first) first = &character, unit = character.mesh->frame().unit;
    for (const Transform& joint : character.pose)
      body.add(glm::vec3(joint.translation));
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
  case CameraPreset::Hands:
  case CameraPreset::RightHand:
    return handCamera(*first, kRight, aspect, options);
  case CameraPreset::LeftHand:
    return handCamera(*first, kLeft, aspect, options);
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

std::vector<FrameView> presetViews(CameraPreset preset, const Scene& scene, const Pane& pane,
                                   const CameraOptions& options, const std::string& prefix) {
  const auto labelled = [&](std::string_view name) {
    return prefix.empty() ? std::string(name) : prefix + ", " + std::string(name);
  };
  if (preset != CameraPreset::Hands) {
    const float aspect = float(pane.width) / float(std::max(pane.height, 1));
    return {
        {pane, presetCamera(preset, scene, aspect, options), labelled(cameraPresetName(preset))}};
  }
  std::vector<FrameView> views;
  const std::vector<Pane> halves = layoutPanes(Layout::SideBySide, pane.width, pane.height);
  for (std::size_t i = 0; i < halves.size(); ++i) {
    Pane area = halves[i];
    area.x += pane.x, area.y += pane.y;
    const CameraPreset hand = i == 0 ? CameraPreset::RightHand : CameraPreset::LeftHand;
    // Under a prefix (a compare pane's name) the pane is labelled once, in its first half.
    const std::string label = !prefix.empty() ? (i == 0 ? prefix : std::string())
                              : i == 0        ? "right hand"
                                              : "left hand";
    views.push_back({area,
                     presetCamera(hand, scene, float(area.width) / float(area.height), options),
                     label, 0, prefix.empty() || i == 0});
  }
  return views;
}

} // namespace twh::render
