#pragma once

#include "core/Error.h"
#include "render/Backdrop.h"
#include "render/ContactShadow.h"
#include "render/Scene.h"

#include <memory>
#include <span>
#include <vector>

class QOpenGLShaderProgram;
class QOpenGLExtraFunctions;

namespace twh::render {

/// A rectangle of the current framebuffer in OpenGL's convention (origin bottom left).
struct FramebufferRect {
  int x = 0;
  int y = 0;
  int width = 1;
  int height = 1;
};

/// One pane of a frame: a scene seen through a camera in a viewport.
struct PaneDraw {
  const Scene* scene = nullptr;
  Camera camera;
  FramebufferRect viewport;
};

/// Draws scenes into whatever framebuffer is bound in the current OpenGL 3.3 core context
/// (a widget's or an offscreen one): background and floor (Backdrop, kept while the camera
/// stays still), contact shadows, characters skinned on the GPU, ghost hands. Owns the GL objects
/// it creates: call initialize() and release() with the same context current (release before that
/// context is destroyed). Character meshes are uploaded on first sight and kept while the scene's
/// mesh lives.
class SceneRenderer {
public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Compiles the shaders and creates buffers; the error carries the compiler's log.
  Result<Done> initialize();
  /// Frees every GL object; safe to call twice or before initialize().
  void release();
  bool initialized() const { return gl_ != nullptr; }

  /// Draws a frame into the bound framebuffer: clears its depth, draws every pane's
  /// backdrop, then each pane's scene through its camera. Panes must not overlap; pixels
  /// outside the rectangle around them are left alone, those between them get the clear
  /// colour.
  void drawFrame(std::span<const PaneDraw> panes);

  const Backdrop& backdrop() const { return backdrop_; }

private:
  struct GpuMesh;
  /// What drawing a pane needs from the CPU: each character's skin matrices, and its
  /// contact shadow, computed and uploaded before the frame's first draw.
  struct PanePose {
    std::vector<std::vector<glm::mat4>> skins;
    bool shadowed = false;
    ShadowSquare shadow;
    unsigned shadowTexture = 0;
  };
  GpuMesh* upload(const std::shared_ptr<const CharacterMesh>& mesh);
  static ShadowCasters shadowCasters(const Scene& scene,
                                     const std::vector<std::vector<glm::mat4>>& skins);
  PanePose pose(const Scene& scene);
  void drawShadow(const ShadowSquare& shadow, unsigned texture, const glm::mat4& viewProjection);
  /// Everything of the pane over its backdrop: shadow, characters, ghosts.
  void drawPane(const Scene& scene, const PanePose& pose, const Camera& camera,
                const FramebufferRect& viewport);

  QOpenGLExtraFunctions* gl_ = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> surface_;
  std::unique_ptr<QOpenGLShaderProgram> shadowProgram_;
  std::unique_ptr<ContactShadow> shadow_;
  Backdrop backdrop_;
  unsigned bonesBuffer_ = 0;
  unsigned emptyVao_ = 0;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;
};

} // namespace twh::render
