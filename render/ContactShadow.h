#pragma once

#include "core/Error.h"

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <vector>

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

/// The square over the casters' footprint, reaching as far as their shadows show.
ShadowSquare shadowSquare(const ShadowCasters& casters);

/// The contact shadow over `square` at resolution x resolution texels, row 0 at the
/// square's -z edge, texel centres sampled: how open the sky is under the capsules (each
/// seen from above, softer and fainter the higher it is, none from 90 cm up), as the
/// factor that darkens the floor's sRGB colour (255 = no shadow). Each capsule touches only
/// the texels within three sigma of it, where its shadow shows at 8 bits.
std::vector<std::uint8_t> shadowTexels(const ShadowCasters& casters, const ShadowSquare& square,
                                       int resolution);

/// The floor's contact shadow in a small texture over the casters' footprint, so that the
/// floor pays one texture fetch a pixel instead of a loop over every capsule. The texels
/// are computed on the CPU (~0.2 ms): drawing them with OpenGL made llvmpipe wait, before
/// the floor could sample them, for all the drawing queued before, the previous frame's
/// included, which serialised the frames. Uploads go round kTextures textures, so that a
/// new one never writes into a texture that frames still in flight sample (which would
/// wait too). Owns its GL objects: initialize() and release() with the same context current.
class ContactShadow {
public:
  /// Texels along each side of the shadow texture: the shadow is soft (its Gaussian is
  /// at least 2 cm wide), so 64 over a footprint of about 2 m looks the same as 128.
  static constexpr int kResolution = 64;
  /// Casters beyond this many are left out.
  static constexpr int kMaxCapsules = 96;
  /// Heights above the floor (cm) from which a capsule casts no shadow.
  static constexpr float kNoShadowFromCentimetres = 90.0f;
  /// Two frames in flight of a 2x2 grid, with a spare.
  static constexpr std::size_t kTextures = 10;

  ContactShadow();
  ~ContactShadow();
  ContactShadow(const ContactShadow&) = delete;
  ContactShadow& operator=(const ContactShadow&) = delete;

  /// Creates the textures.
  Result<Done> initialize(QOpenGLExtraFunctions& gl);
  /// Frees the GL objects; safe to call twice or before initialize().
  void release();

  /// Puts the casters' shadow into the next texture and returns the square it covers.
  /// Casters equal to the last ones keep the texture as it is (the panes of a grid showing
  /// one scene).
  ShadowSquare update(const ShadowCasters& casters);
  /// The GL name of the texture of the last update (one red channel: the factor of the
  /// floor's sRGB colour, 1 where it is fully lit).
  unsigned texture() const { return textures_[current_]; }

private:
  QOpenGLExtraFunctions* gl_ = nullptr;
  std::array<unsigned, kTextures> textures_{};
  std::size_t current_ = 0;
  std::optional<ShadowCasters> drawn_; ///< what the current texture shows
  ShadowSquare drawnSquare_;
};

} // namespace twh::render
