#include "render/Camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace twh::render {
namespace {

constexpr float kMaxPitch = 89.5f;

glm::vec3 viewDirection(float yaw, float pitch) {
  const float y = glm::radians(yaw), p = glm::radians(pitch);
  return {std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p)};
}

} // namespace

glm::vec3 Camera::position() const {
  return target + viewDirection(yaw, std::clamp(pitch, -kMaxPitch, kMaxPitch)) * distance;
}

glm::mat4 Camera::view() const {
  const glm::mat4 level = glm::lookAt(position(), target, glm::vec3(0, 1, 0));
  if (roll == 0.0f) return level;
  return glm::rotate(glm::mat4(1.0f), glm::radians(roll), glm::vec3(0, 0, 1)) * level;
}

glm::mat4 Camera::projection(float aspect) const {
  const float nearPlane = std::max(distance * 0.02f, 1e-3f);
  return glm::perspective(glm::radians(std::clamp(fovY, 5.0f, 120.0f)), aspect, nearPlane,
                          distance * 20.0f + 1.0f);
}

void Camera::orbit(float yawDegrees, float pitchDegrees) {
  yaw = std::fmod(yaw + yawDegrees, 360.0f);
  pitch = std::clamp(pitch + pitchDegrees, -kMaxPitch, kMaxPitch);
}

void Camera::pan(float right, float up) {
  const glm::mat4 v = view();
  const glm::vec3 rightAxis(v[0][0], v[1][0], v[2][0]);
  const glm::vec3 upAxis(v[0][1], v[1][1], v[2][1]);
  const float height =
      2.0f * distance * std::tan(glm::radians(std::clamp(fovY, 5.0f, 120.0f)) * 0.5f);
  target += (rightAxis * right + upAxis * up) * height;
}

void Camera::zoom(float factor) {
  if (factor > 0.0f) distance = std::max(distance / factor, 1e-3f);
}

Camera CameraAdjustment::appliedTo(Camera camera) const {
  camera.orbit(yaw, pitch);
  camera.zoom(zoom);
  if (right != 0.0f || up != 0.0f) camera.pan(right, up);
  return camera;
}

glm::vec3 Camera::project(glm::vec3 world, int width, int height) const {
  const glm::vec4 clip = projection(float(width) / float(height)) * view() * glm::vec4(world, 1.0f);
  const float w = clip.w;
  const glm::vec2 ndc = glm::vec2(clip) / (std::abs(w) > 1e-9f ? w : 1e-9f);
  return {(ndc.x * 0.5f + 0.5f) * float(width), (0.5f - ndc.y * 0.5f) * float(height), w};
}

} // namespace twh::render
