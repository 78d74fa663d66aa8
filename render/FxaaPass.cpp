#include "render/FxaaPass.h"

#include "render/ShaderProgram.h"
#include "render/ShaderSources.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <algorithm>
#include <cmath>
#include <glm/trigonometric.hpp>

namespace twh::render {
namespace {

/// Margin on each joint's surface reach (CharacterMesh::surfaceReach, measured at the bind
/// pose): blended skinning moves the surface a little off its joint's rigid path.
constexpr float kReachMargin = 1.15f;
constexpr float kReachSlackCentimetres = 2.0f;

} // namespace

FxaaPass::FxaaPass() = default;
FxaaPass::~FxaaPass() = default;

Result<Done> FxaaPass::initialize(QOpenGLExtraFunctions& gl) {
  auto program = buildProgram("fxaa.vert + fxaa.frag", shaders::kFxaaVert, shaders::kFxaaFrag);
  if (!program) return program.error();
  gl_ = &gl;
  program_ = std::move(program.value());
  gl_->glGenVertexArrays(1, &emptyVao_);
  return Done{};
}

void FxaaPass::release() {
  if (!gl_) return;
  gl_->glDeleteVertexArrays(1, &emptyVao_);
  emptyVao_ = 0;
  program_.reset();
  gl_ = nullptr;
}

void FxaaPass::apply(unsigned texture, int width, int height, std::span<const Region> regions) {
  gl_->glViewport(0, 0, width, height);
  gl_->glEnable(GL_SCISSOR_TEST);
  gl_->glDisable(GL_DEPTH_TEST);
  gl_->glDisable(GL_BLEND);
  program_->bind();
  program_->setUniformValue("uImage", 0);
  program_->setUniformValue("uTexel", 1.0f / float(width), 1.0f / float(height));
  gl_->glActiveTexture(GL_TEXTURE0);
  gl_->glBindTexture(GL_TEXTURE_2D, texture);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_->glBindVertexArray(emptyVao_);
  for (const Region& region : regions) {
    if (region.width <= 0 || region.height <= 0) continue;
    gl_->glScissor(region.x, region.y, region.width, region.height);
    gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  gl_->glBindVertexArray(0);
  gl_->glDisable(GL_SCISSOR_TEST);
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
}

FxaaPass::Region FxaaPass::characterRegion(const Scene& scene, const Camera& camera,
                                           const Pane& pane, int height) {
  const FxaaPass::Region whole{pane.x, height - pane.y - pane.height, pane.width, pane.height};
  const float focal = 0.5f * float(pane.height) /
                      std::tan(glm::radians(std::clamp(camera.fovY, 5.0f, 120.0f)) * 0.5f);
  const float nearest = std::max(camera.distance * 0.02f, 1e-3f);
  float left = 1e30f, right = -1e30f, top = 1e30f, bottom = -1e30f;
  for (const SceneCharacter& character : scene.characters) {
    if (!character.mesh || character.pose.size() != character.mesh->jointCount()) continue;
    const std::vector<float>& surface = character.mesh->surfaceReach();
    const float slack = kReachSlackCentimetres * character.mesh->frame().unit;
    for (std::size_t j = 0; j < character.pose.size(); ++j) {
      const float reach = surface[j] * kReachMargin + slack;
      const glm::vec3 p =
          camera.project(glm::vec3(character.pose[j].translation), pane.width, pane.height);
      if (p.z <= nearest + reach) return whole;
      const float radius = reach * focal / p.z + 2.0f;
      left = std::min(left, p.x - radius), right = std::max(right, p.x + radius);
      top = std::min(top, p.y - radius), bottom = std::max(bottom, p.y + radius);
    }
  }
  const int x0 = std::clamp(int(std::floor(left)), 0, pane.width);
  const int x1 = std::clamp(int(std::ceil(right)), 0, pane.width);
  const int y0 = std::clamp(int(std::floor(top)), 0, pane.height);
  const int y1 = std::clamp(int(std::ceil(bottom)), 0, pane.height);
  if (x1 <= x0 || y1 <= y0) return {};
  return {pane.x + x0, height - (pane.y + y1), x1 - x0, y1 - y0};
}

} // namespace twh::render
