#pragma once

#include "core/Error.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <optional>
#include <vector>

class QOpenGLShaderProgram;
class QOpenGLExtraFunctions;

namespace twh::render {

/// The body pieces that cast the floor's contact shadow, in world space: capsule i runs
/// from starts[i].xyz (radius starts[i].w) to ends[i].xyz.
struct ShadowCasters {
  std::vector<glm::vec4> starts;
  std::vector<glm::vec4> ends;
  float unit = 1.0f;        ///< scene units per centimetre
  float floorHeight = 0.0f; ///< height of the floor plane
  bool operator==(const ShadowCasters&) const = default;
};

/// The square of the floor a shadow texture covers: centre.xz +- halfSize.
struct ShadowSquare {
  glm::vec3 centre{0.0f};
  float halfSize = 1.0f;
};

/// The floor's contact shadow drawn once a frame into a small texture over the casters'
/// footprint, so that the floor pays one texture fetch a pixel instead of a loop over
/// every capsule (the cost of the floor on llvmpipe). Owns its GL objects: initialize()
/// and release() with the same context current.
class ContactShadow {
public:
  /// Texels along each side of the shadow texture: the shadow is soft (its Gaussian is
  /// at least 2 cm wide), so 64 over a footprint of about 2 m looks the same as 128.
  static constexpr int kResolution = 64;
  /// Casters beyond this many are left out (shadow.frag's kMaxCapsules).
  static constexpr int kMaxCapsules = 96;

  ContactShadow();
  ~ContactShadow();
  ContactShadow(const ContactShadow&) = delete;
  ContactShadow& operator=(const ContactShadow&) = delete;

  /// Compiles the shader and creates the texture; the error carries the compiler's log.
  Result<Done> initialize(QOpenGLExtraFunctions& gl);
  /// Frees the GL objects; safe to call twice or before initialize().
  void release();

  /// Draws the casters' shadow into the texture and returns the square it covers; the
  /// framebuffer, viewport and scissor test bound before are restored. Casters equal to
  /// the last ones keep the texture as it is (the panes of a grid showing one scene).
  ShadowSquare update(const ShadowCasters& casters);
  /// The GL name of the texture (one red channel: the factor of the floor's sRGB colour,
  /// 1 where it is fully lit).
  unsigned texture() const { return texture_; }

private:
  QOpenGLExtraFunctions* gl_ = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> program_;
  unsigned texture_ = 0;
  unsigned framebuffer_ = 0;
  unsigned emptyVao_ = 0;
  std::optional<ShadowCasters> drawn_; ///< what the texture shows
  ShadowSquare drawnSquare_;
};

} // namespace twh::render
