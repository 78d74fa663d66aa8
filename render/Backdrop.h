#pragma once

#include "core/Error.h"
#include "render/Camera.h"

#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <vector>

class QOpenGLExtraFunctions;
class QOpenGLFramebufferObject;
class QOpenGLShaderProgram;

namespace twh::render {

/// Everything a pane's backdrop depends on: what it shows is a function of these alone.
struct BackdropKey {
  int width = 1, height = 1; ///< the pane's size in pixels
  Camera camera;
  bool floor = true;
  glm::vec3 floorCentre{0.0f}; ///< the floor square's centre, on the floor plane
  float unit = 1.0f;           ///< scene units per centimetre
  bool operator==(const BackdropKey&) const = default;
};

/// One pane of a frame's backdrop: what it shows and where (in the bound framebuffer).
struct BackdropPane {
  BackdropKey key;
  int x = 0, y = 0; ///< the viewport's bottom left corner, OpenGL's convention
  bool operator==(const BackdropPane&) const = default;
};

/// The part of a frame that does not move with the characters: each pane's background
/// gradient and floor with its grid (the contact shadow is drawn over it afterwards). On
/// llvmpipe it costs more than the characters (every pixel is shaded, half of them twice);
/// through cameras that stay still it is the same picture every frame, so a frame's
/// backdrop seen again is drawn once into an image of its own and from then on copied
/// into the frame with one blit (llvmpipe copies whole tiles; one blit for all the panes,
/// as each blit ends the rasteriser's scene). Cameras that move every frame get it drawn
/// directly: building an image costs a wait for the rasteriser (the blit reads what was
/// just drawn). Multisampled targets get it drawn directly too.
/// Owns its GL objects: initialize() and release() with the same context current.
class Backdrop {
public:
  /// Frames' backdrops kept (a layout and another one the user switches to and back).
  static constexpr std::size_t kCached = 4;

  Backdrop();
  ~Backdrop();
  Backdrop(const Backdrop&) = delete;
  Backdrop& operator=(const Backdrop&) = delete;

  /// Compiles the shaders; the error carries the compiler's log.
  Result<Done> initialize(QOpenGLExtraFunctions& gl);
  /// Frees every GL object; safe to call twice or before initialize().
  void release();

  /// Draws the panes' backdrops into the bound framebuffer, with depth test and blending
  /// off, first thing in a frame; pixels between the panes get the clear colour. Leaves
  /// the scissor test off.
  void draw(std::span<const BackdropPane> panes);

  /// Frames whose backdrop was copied from a kept image since initialize(), and images
  /// built: for tests.
  std::uint64_t copies() const { return copies_; }
  std::uint64_t builds() const { return builds_; }

private:
  struct Kept {
    std::vector<BackdropPane> panes;
    std::unique_ptr<QOpenGLFramebufferObject> image; ///< null until seen again
    int x = 0, y = 0;                                ///< where the image goes
    std::uint64_t lastUse = 0;
  };
  Kept& keep(std::span<const BackdropPane> panes);
  void drawPane(const BackdropKey& key, int x, int y);
  void build(Kept& kept);

  QOpenGLExtraFunctions* gl_ = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> background_;
  std::unique_ptr<QOpenGLShaderProgram> floor_;
  unsigned emptyVao_ = 0;
  std::vector<Kept> kept_;
  std::uint64_t uses_ = 0, copies_ = 0, builds_ = 0;
};

} // namespace twh::render
