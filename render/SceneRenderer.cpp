#include "render/SceneRenderer.h"

#include "render/ContactShadow.h"
#include "render/ShaderProgram.h"
#include "render/ShaderSources.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/trigonometric.hpp>

namespace twh::render {
namespace {

constexpr float kXrayAlpha = 0.30f;

glm::vec3 linear(glm::vec3 srgb) {
  return glm::pow(glm::clamp(srgb, 0.0f, 1.0f), glm::vec3(2.2f));
}

bool drawable(const SceneCharacter& character) {
  return character.mesh && character.pose.size() == character.mesh->jointCount();
}

/// Bodies shorter than this on screen (an adult's 172 cm at the hips' depth) are drawn
/// with the coarse mesh, whose pieces are still more than a few pixels per side there.
constexpr float kCoarseBelowPixels = 400.0f;

CharacterMesh::Detail detailFor(const SceneCharacter& character, const Camera& camera,
                                const FramebufferRect& viewport) {
  const CharacterMesh& mesh = *character.mesh;
  const glm::vec3 hips(character.pose[std::size_t(mesh.landmarks().hips)].translation);
  const glm::vec3 eye = camera.position();
  const float depth = glm::dot(hips - eye, glm::normalize(camera.target - eye));
  if (depth <= 0.0f) return CharacterMesh::Detail::Full;
  const float focal = 0.5f * float(viewport.height) /
                      std::tan(glm::radians(std::clamp(camera.fovY, 5.0f, 120.0f)) * 0.5f);
  const float height = 172.0f * mesh.frame().unit * focal / depth;
  return height < kCoarseBelowPixels ? CharacterMesh::Detail::Coarse : CharacterMesh::Detail::Full;
}

} // namespace

struct SceneRenderer::GpuMesh {
  const CharacterMesh* key = nullptr;
  std::weak_ptr<const CharacterMesh> owner;
  unsigned vao = 0, vertexBuffer = 0, indexBuffer = 0;
};

SceneRenderer::SceneRenderer() = default;
SceneRenderer::~SceneRenderer() = default;

Result<Done> SceneRenderer::initialize() {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (!context) return Error{"", 0, "no current OpenGL context"};
  if (context->format().version() < qMakePair(3, 3))
    return Error{"", 0,
                 "OpenGL 3.3 or newer is needed; the context offers " +
                     std::to_string(context->format().majorVersion()) + "." +
                     std::to_string(context->format().minorVersion())};
  auto surface =
      buildProgram("skinned.vert + surface.frag", shaders::kSkinnedVert, shaders::kSurfaceFrag);
  if (!surface) return surface.error();
  auto shadowProgram =
      buildProgram("floor.vert + shadow.frag", shaders::kFloorVert, shaders::kShadowFrag);
  if (!shadowProgram) return shadowProgram.error();
  auto shadow = std::make_unique<ContactShadow>();
  if (auto ready = shadow->initialize(*context->extraFunctions()); !ready) return ready.error();
  if (auto ready = backdrop_.initialize(*context->extraFunctions()); !ready) return ready.error();
  gl_ = context->extraFunctions();
  shadow_ = std::move(shadow);
  surface_ = std::move(surface.value());
  shadowProgram_ = std::move(shadowProgram.value());
  const unsigned block = gl_->glGetUniformBlockIndex(surface_->programId(), "Bones");
  gl_->glUniformBlockBinding(surface_->programId(), block, 0);
  gl_->glGenBuffers(1, &bonesBuffer_);
  gl_->glBindBuffer(GL_UNIFORM_BUFFER, bonesBuffer_);
  gl_->glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(CharacterMesh::kMaxBones * sizeof(glm::mat4)),
                    nullptr, GL_DYNAMIC_DRAW);
  gl_->glBindBuffer(GL_UNIFORM_BUFFER, 0);
  gl_->glGenVertexArrays(1, &emptyVao_);
  return Done{};
}

void SceneRenderer::release() {
  if (!gl_) return;
  for (const auto& mesh : meshes_) {
    gl_->glDeleteVertexArrays(1, &mesh->vao);
    gl_->glDeleteBuffers(1, &mesh->vertexBuffer);
    gl_->glDeleteBuffers(1, &mesh->indexBuffer);
  }
  meshes_.clear();
  gl_->glDeleteBuffers(1, &bonesBuffer_);
  gl_->glDeleteVertexArrays(1, &emptyVao_);
  bonesBuffer_ = emptyVao_ = 0;
  shadow_->release();
  shadow_.reset();
  backdrop_.release();
  surface_.reset();
  shadowProgram_.reset();
  gl_ = nullptr;
}

SceneRenderer::GpuMesh* SceneRenderer::upload(const std::shared_ptr<const CharacterMesh>& mesh) {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    if ((*it)->owner.expired()) {
      gl_->glDeleteVertexArrays(1, &(*it)->vao);
      gl_->glDeleteBuffers(1, &(*it)->vertexBuffer);
      gl_->glDeleteBuffers(1, &(*it)->indexBuffer);
      it = meshes_.erase(it);
    } else if ((*it)->key == mesh.get()) {
      return it->get();
    } else {
      ++it;
    }
  }
  auto gpu = std::make_unique<GpuMesh>();
  gpu->key = mesh.get();
  gpu->owner = mesh;
  gl_->glGenVertexArrays(1, &gpu->vao);
  gl_->glBindVertexArray(gpu->vao);
  gl_->glGenBuffers(1, &gpu->vertexBuffer);
  gl_->glBindBuffer(GL_ARRAY_BUFFER, gpu->vertexBuffer);
  gl_->glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh->vertices().size() * sizeof(SkinnedVertex)),
                    mesh->vertices().data(), GL_STATIC_DRAW);
  gl_->glGenBuffers(1, &gpu->indexBuffer);
  gl_->glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu->indexBuffer);
  gl_->glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                    GLsizeiptr(mesh->indices().size() * sizeof(std::uint32_t)),
                    mesh->indices().data(), GL_STATIC_DRAW);
  const auto stride = GLsizei(sizeof(SkinnedVertex));
  auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  gl_->glEnableVertexAttribArray(0);
  gl_->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                             offset(offsetof(SkinnedVertex, position)));
  gl_->glEnableVertexAttribArray(1);
  gl_->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                             offset(offsetof(SkinnedVertex, normal)));
  gl_->glEnableVertexAttribArray(2);
  gl_->glVertexAttribIPointer(2, 4, GL_UNSIGNED_BYTE, stride,
                              offset(offsetof(SkinnedVertex, bones)));
  gl_->glEnableVertexAttribArray(3);
  gl_->glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride,
                             offset(offsetof(SkinnedVertex, weights)));
  gl_->glBindVertexArray(0);
  meshes_.push_back(std::move(gpu));
  return meshes_.back().get();
}

ShadowCasters SceneRenderer::shadowCasters(const Scene& scene,
                                           const std::vector<std::vector<glm::mat4>>& skins) {
  ShadowCasters casters;
  bool first = true;
  for (std::size_t c = 0; c < scene.characters.size(); ++c) {
    const SceneCharacter& character = scene.characters[c];
    if (!drawable(character)) continue;
    const CharacterMesh& mesh = *character.mesh;
    if (first) casters.unit = mesh.frame().unit, casters.floorHeight = mesh.frame().floor;
    first = false;
    for (const ShadowCapsule& capsule : mesh.shadowCapsules()) {
      if (int(casters.starts.size()) == ContactShadow::kMaxCapsules) break;
      const glm::mat4& skin = skins[c][std::size_t(capsule.bone)];
      const glm::vec3 a(skin * glm::vec4(capsule.a, 1.0f)), b(skin * glm::vec4(capsule.b, 1.0f));
      // A capsule whose every point is that high casts no shadow at all (a factor of
      // exactly 1): leave it out of the per-texel loop.
      if (std::min(a.y, b.y) - capsule.radius - casters.floorHeight >=
          ContactShadow::kNoShadowFromCentimetres * casters.unit)
        continue;
      casters.starts.emplace_back(a, capsule.radius);
      casters.ends.emplace_back(b, 0.0f);
    }
  }
  return casters;
}

SceneRenderer::PanePose SceneRenderer::pose(const Scene& scene) {
  PanePose out;
  out.skins.resize(scene.characters.size());
  for (std::size_t c = 0; c < scene.characters.size(); ++c) {
    const SceneCharacter& character = scene.characters[c];
    if (!drawable(character)) continue;
    out.skins[c].resize(character.mesh->jointCount());
    character.mesh->skinMatrices(character.pose, out.skins[c]);
  }
  const ShadowCasters casters = shadowCasters(scene, out.skins);
  out.shadowed = scene.floor && !casters.starts.empty();
  if (out.shadowed) {
    out.shadow = shadow_->update(casters);
    out.shadowTexture = shadow_->texture();
  }
  return out;
}

void SceneRenderer::drawShadow(const ShadowSquare& shadow, unsigned texture,
                               const glm::mat4& viewProjection) {
  shadowProgram_->bind();
  shadowProgram_->setUniformValue("uViewProjection",
                                  QMatrix4x4(glm::value_ptr(glm::transpose(viewProjection))));
  shadowProgram_->setUniformValue("uCentre", shadow.centre.x, shadow.centre.y, shadow.centre.z);
  shadowProgram_->setUniformValue("uHalfSize", shadow.halfSize);
  shadowProgram_->setUniformValue("uShadow", 0);
  gl_->glActiveTexture(GL_TEXTURE0);
  gl_->glBindTexture(GL_TEXTURE_2D, texture);
  gl_->glEnable(GL_BLEND);
  gl_->glBlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ZERO, GL_ONE);
  gl_->glDisable(GL_CULL_FACE);
  gl_->glBindVertexArray(emptyVao_);
  gl_->glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  gl_->glDisable(GL_BLEND);
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
}

void SceneRenderer::drawFrame(std::span<const PaneDraw> panes) {
  if (!gl_) return;
  // The CPU's share of every pane first: on llvmpipe the backdrop's copy below waits for
  // the rasteriser to finish the frame before, and this work overlaps that.
  // Panes showing one scene through several cameras share its pose.
  std::vector<PanePose> poses;
  std::vector<std::size_t> poseOf(panes.size());
  for (std::size_t i = 0; i < panes.size(); ++i) {
    const auto same = std::find_if(panes.begin(), panes.begin() + std::ptrdiff_t(i),
                                   [&](const PaneDraw& p) { return p.scene == panes[i].scene; });
    if (same != panes.begin() + std::ptrdiff_t(i)) {
      poseOf[i] = poseOf[std::size_t(same - panes.begin())];
      continue;
    }
    poseOf[i] = poses.size();
    poses.push_back(pose(*panes[i].scene));
  }
  // One clear of the whole framebuffer: clearing each pane's own part instead is a
  // scissored clear, which Mesa draws as a quad (on llvmpipe a pass over every pixel).
  gl_->glDisable(GL_SCISSOR_TEST);
  gl_->glDepthMask(GL_TRUE);
  gl_->glClear(GL_DEPTH_BUFFER_BIT);
  std::vector<BackdropPane> backdrops;
  for (const PaneDraw& pane : panes) {
    const Scene& scene = *pane.scene;
    const auto first = std::find_if(scene.characters.begin(), scene.characters.end(), drawable);
    const BodyFrame frame = first == scene.characters.end() ? BodyFrame{} : first->mesh->frame();
    // The floor lies under what the camera looks at, so that it stays still with the camera.
    backdrops.push_back(
        {{pane.viewport.width, pane.viewport.height, pane.camera, scene.floor,
          glm::vec3(pane.camera.target.x, frame.floor, pane.camera.target.z), frame.unit},
         pane.viewport.x,
         pane.viewport.y});
  }
  backdrop_.draw(backdrops);
  for (std::size_t i = 0; i < panes.size(); ++i)
    drawPane(*panes[i].scene, poses[poseOf[i]], panes[i].camera, panes[i].viewport);
}

void SceneRenderer::drawPane(const Scene& scene, const PanePose& pose, const Camera& camera,
                             const FramebufferRect& viewport) {
  gl_->glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  gl_->glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
  gl_->glEnable(GL_SCISSOR_TEST);
  gl_->glDepthMask(GL_TRUE);
  const std::vector<std::vector<glm::mat4>>& skins = pose.skins;

  const glm::mat4 viewProjection =
      camera.projection(float(viewport.width) / float(viewport.height)) * camera.view();
  if (pose.shadowed) drawShadow(pose.shadow, pose.shadowTexture, viewProjection);
  gl_->glEnable(GL_DEPTH_TEST);
  gl_->glDepthFunc(GL_LEQUAL);

  // Lights follow the camera so that any view shows the form: key from above left of the
  // eye, fill from the right.
  const glm::mat4 view = camera.view();
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 toEye = glm::normalize(camera.position() - camera.target);
  const glm::vec3 key = glm::normalize(toEye * 0.7f - right * 0.55f + glm::vec3(0, 0.9f, 0));
  const glm::vec3 fill = glm::normalize(toEye * 0.5f + right * 0.8f - glm::vec3(0, 0.1f, 0));
  const glm::vec3 eye = camera.position();
  surface_->bind();
  surface_->setUniformValue("uViewProjection",
                            QMatrix4x4(glm::value_ptr(glm::transpose(viewProjection))));
  surface_->setUniformValue("uEye", eye.x, eye.y, eye.z);
  surface_->setUniformValue("uKeyDirection", key.x, key.y, key.z);
  surface_->setUniformValue("uFillDirection", fill.x, fill.y, fill.z);
  gl_->glBindBufferBase(GL_UNIFORM_BUFFER, 0, bonesBuffer_);
  gl_->glEnable(GL_CULL_FACE);
  gl_->glCullFace(GL_BACK);

  auto setSkin = [&](const std::vector<glm::mat4>& skin) {
    gl_->glBindBuffer(GL_UNIFORM_BUFFER, bonesBuffer_);
    gl_->glBufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(skin.size() * sizeof(glm::mat4)),
                         skin.data());
  };
  auto setColour = [&](glm::vec3 srgb, float alpha) {
    const glm::vec3 c = linear(srgb);
    surface_->setUniformValue("uColour", c.x, c.y, c.z, alpha);
  };
  auto drawRange = [&](IndexRange range) {
    gl_->glDrawElements(
        GL_TRIANGLES, GLsizei(range.count), GL_UNSIGNED_INT,
        reinterpret_cast<const void*>(std::size_t(range.first) * sizeof(std::uint32_t)));
  };
  for (std::size_t c = 0; c < scene.characters.size(); ++c) {
    const SceneCharacter& character = scene.characters[c];
    if (!drawable(character)) continue;
    const GpuMesh* gpu = upload(character.mesh);
    const CharacterMesh& mesh = *character.mesh;
    const CharacterMesh::Detail detail = detailFor(character, camera, viewport);
    gl_->glBindVertexArray(gpu->vao);
    setSkin(skins[c]);
    surface_->setUniformValue("uInflate", 0.0f);
    surface_->setUniformValue("uFloor", mesh.frame().floor);
    surface_->setUniformValue("uUnit", mesh.frame().unit);
    if (scene.mode != DrawMode::Mesh) {
      setColour({0.93f, 0.55f, 0.18f}, 1.0f);
      drawRange(mesh.skeleton());
    }
    if (scene.mode == DrawMode::Mesh) {
      setColour(character.colour, 1.0f);
      drawRange(mesh.body(detail));
    } else if (scene.mode == DrawMode::Both) {
      gl_->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      drawRange(mesh.body(detail));
      gl_->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      gl_->glEnable(GL_BLEND);
      gl_->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
      gl_->glDepthMask(GL_FALSE);
      setColour(character.colour, kXrayAlpha);
      drawRange(mesh.body(detail));
      gl_->glDepthMask(GL_TRUE);
      gl_->glDisable(GL_BLEND);
    }
  }
  if (scene.ghosts) {
    gl_->glEnable(GL_BLEND);
    gl_->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl_->glDepthMask(GL_FALSE);
    for (const SceneCharacter& character : scene.characters) {
      if (!drawable(character)) continue;
      const GpuMesh* gpu = upload(character.mesh);
      const CharacterMesh& mesh = *character.mesh;
      const CharacterMesh::Detail detail = detailFor(character, camera, viewport);
      gl_->glBindVertexArray(gpu->vao);
      surface_->setUniformValue("uInflate", 0.15f * mesh.frame().unit);
      std::vector<glm::mat4> skin(mesh.jointCount());
      for (const GhostHands& ghost : character.ghosts) {
        if (!mesh.skinMatrices(ghost.pose, skin)) continue;
        setSkin(skin);
        setColour(ghost.colour, ghost.opacity);
        drawRange(mesh.leftHand(detail));
        drawRange(mesh.rightHand(detail));
      }
    }
    gl_->glDepthMask(GL_TRUE);
    gl_->glDisable(GL_BLEND);
  }
  gl_->glBindVertexArray(0);
  gl_->glDisable(GL_CULL_FACE);
  gl_->glDisable(GL_SCISSOR_TEST);
}

} // namespace twh::render
