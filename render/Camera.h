#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace twh::render {

/// An orbit camera, every value numeric so that a render is reproducible: it looks at
/// `target` from `distance` away, turned `yaw` degrees about +Y (0 looks from +Z toward
/// -Z) and raised `pitch` degrees (positive looks down, clamped to +-89.5), then turned
/// `roll` degrees about its line of sight (positive turns the picture counter-clockwise).
/// Units are the scene's (centimetres for TWH).
struct Camera {
  glm::vec3 target{0.0f, 90.0f, 0.0f};
  float yaw = 0.0f;
  float pitch = 5.0f;
  float distance = 450.0f;
  float fovY = 30.0f; ///< vertical field of view in degrees, clamped to [5, 120]
  float roll = 0.0f;

  glm::vec3 position() const;
  glm::mat4 view() const;
  /// Perspective for width / height `aspect`; near and far planes follow the distance.
  glm::mat4 projection(float aspect) const;

  /// Turns around the target by degrees (pitch stays within +-89.5).
  void orbit(float yawDegrees, float pitchDegrees);
  /// Moves target and eye in the view plane by fractions of the visible height
  /// (right and up positive).
  void pan(float right, float up);
  /// Moves toward the target by `factor` (2 halves the distance); factors <= 0 are ignored.
  void zoom(float factor);

  /// Where a world point lands in an image of width x height pixels (x right, y down,
  /// pixel centres at .5); z is the clip-space w (negative behind the camera).
  glm::vec3 project(glm::vec3 world, int width, int height) const;

  bool operator==(const Camera&) const = default;
};

/// What a user turned, zoomed and panned a computed camera by, kept while the camera is
/// computed again (a preset that follows the pose, a resized view), so that the change
/// stays as the take plays.
struct CameraAdjustment {
  float yaw = 0.0f;
  float pitch = 0.0f;
  float zoom = 1.0f;  ///< distance divided by this
  float right = 0.0f; ///< pan, in fractions of the visible height
  float up = 0.0f;

  bool moved() const { return *this != CameraAdjustment{}; }
  /// The camera turned by (yaw, pitch), then zoomed, then panned.
  Camera appliedTo(Camera camera) const;
  bool operator==(const CameraAdjustment&) const = default;
};

} // namespace twh::render
