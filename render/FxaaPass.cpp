#include "render/FxaaPass.h"

#include "render/ShaderProgram.h"
#include "render/ShaderSources.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>

namespace twh::render {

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

} // namespace twh::render
