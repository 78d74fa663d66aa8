#pragma once

#include "core/Error.h"
#include "render/ContactShadow.h"
#include "render/Scene.h"

#include <memory>
#include <vector>

class QOpenGLShaderProgram;
class QOpenGLExtraFunctions;

namespace twh::render {

/// A rectangle of the current framebuffer in OpenGL's convention (origin bottom left).
struct Viewport {
  int x = 0;
  int y = 0;
  int width = 1;
  int height = 1;
};

/// Draws scenes into whatever framebuffer is bound in the current OpenGL 3.3 core context
/// (a widget's or an offscreen one): background, floor with contact shadows, characters
/// skinned on the GPU, ghost hands. Owns the GL objects it creates: call initialize() and
/// release() with the same context current (release before that context is destroyed).
/// Character meshes are uploaded on first sight and kept while the scene's mesh lives.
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

  /// Clears the depth of the whole bound framebuffer: once before its panes are drawn.
  /// (Clearing each pane's own part instead is a scissored clear, which Mesa draws as a
  /// quad: on llvmpipe a pass over every pixel.)
  void clearDepth();
  /// Draws the scene through the camera into the viewport, which must not overlap one
  /// drawn into since the last clearDepth(); pixels outside it are left alone.
  void draw(const Scene& scene, const Camera& camera, const Viewport& viewport);

private:
  struct GpuMesh;
  GpuMesh* upload(const std::shared_ptr<const CharacterMesh>& mesh);
  static ShadowCasters shadowCasters(const Scene& scene,
                                     const std::vector<std::vector<glm::mat4>>& skins);
  void drawFloor(const Scene& scene, const ShadowCasters& casters, const ShadowSquare& shadow,
                 const glm::mat4& viewProjection);

  QOpenGLExtraFunctions* gl_ = nullptr;
  std::unique_ptr<QOpenGLShaderProgram> surface_;
  std::unique_ptr<QOpenGLShaderProgram> floor_;
  std::unique_ptr<QOpenGLShaderProgram> background_;
  std::unique_ptr<ContactShadow> shadow_;
  unsigned bonesBuffer_ = 0;
  unsigned emptyVao_ = 0;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;
};

} // namespace twh::render
