#include "render/ContactShadow.h"

#include "render/ShaderSources.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLShaderProgram>
#include <algorithm>
#include <glm/common.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace twh::render {
namespace {

/// How far (scene units) beyond its axis a capsule's shadow shows: shadow.frag's Gaussian
/// at three sigma of the capsule's lowest point, plus its core.
float shadowReach(glm::vec4 start, glm::vec4 end, const ShadowCasters& casters) {
  const float radius = start.w;
  const float height = std::max(std::min(start.y, end.y) - casters.floorHeight - radius, 0.0f);
  const float sigma = 0.5f * radius + 0.35f * height + 2.0f * casters.unit;
  return 0.6f * radius + 3.0f * sigma;
}

} // namespace

ContactShadow::ContactShadow() = default;
ContactShadow::~ContactShadow() = default;

Result<Done> ContactShadow::initialize(QOpenGLExtraFunctions& gl) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, shaders::kShadowVert) ||
      !program->addShaderFromSourceCode(QOpenGLShader::Fragment, shaders::kShadowFrag) ||
      !program->link())
    return Error{"shadow.vert + shadow.frag", 0,
                 "shader program failed: " + program->log().toStdString()};
  gl_ = &gl;
  program_ = std::move(program);
  gl_->glGenTextures(1, &texture_);
  gl_->glBindTexture(GL_TEXTURE_2D, texture_);
  gl_->glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kResolution, kResolution, 0, GL_RED, GL_UNSIGNED_BYTE,
                    nullptr);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl_->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl_->glBindTexture(GL_TEXTURE_2D, 0);
  GLint previous = 0;
  gl_->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  gl_->glGenFramebuffers(1, &framebuffer_);
  gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
  gl_->glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_,
                              0);
  const GLenum status = gl_->glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
  gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previous));
  gl_->glGenVertexArrays(1, &emptyVao_);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    release();
    return Error{"", 0, "the contact shadow's framebuffer (a red 8-bit texture) is incomplete"};
  }
  return Done{};
}

void ContactShadow::release() {
  if (!gl_) return;
  gl_->glDeleteFramebuffers(1, &framebuffer_);
  gl_->glDeleteTextures(1, &texture_);
  gl_->glDeleteVertexArrays(1, &emptyVao_);
  framebuffer_ = texture_ = emptyVao_ = 0;
  program_.reset();
  drawn_.reset();
  gl_ = nullptr;
}

ShadowSquare ContactShadow::update(const ShadowCasters& casters) {
  if (drawn_ && *drawn_ == casters) return drawnSquare_;
  const std::size_t count = std::min<std::size_t>(casters.starts.size(), kMaxCapsules);
  glm::vec2 low(1e30f), high(-1e30f);
  for (std::size_t i = 0; i < count; ++i) {
    const float reach = shadowReach(casters.starts[i], casters.ends[i], casters);
    for (const glm::vec4& end : {casters.starts[i], casters.ends[i]}) {
      low = glm::min(low, glm::vec2(end.x, end.z) - reach);
      high = glm::max(high, glm::vec2(end.x, end.z) + reach);
    }
  }
  ShadowSquare square;
  if (count == 0) low = high = glm::vec2(0.0f);
  const glm::vec2 middle = 0.5f * (low + high);
  square.centre = {middle.x, casters.floorHeight, middle.y};
  square.halfSize = std::max(0.5f * std::max(high.x - low.x, high.y - low.y), casters.unit);

  GLint previousFramebuffer = 0;
  GLint viewport[4] = {0, 0, 1, 1};
  gl_->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousFramebuffer);
  gl_->glGetIntegerv(GL_VIEWPORT, viewport);
  const bool scissor = gl_->glIsEnabled(GL_SCISSOR_TEST);
  gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer_);
  gl_->glViewport(0, 0, kResolution, kResolution);
  gl_->glDisable(GL_SCISSOR_TEST);
  gl_->glDisable(GL_DEPTH_TEST);
  gl_->glDisable(GL_BLEND);
  program_->bind();
  program_->setUniformValue("uCentre", square.centre.x, square.centre.y, square.centre.z);
  program_->setUniformValue("uHalfSize", square.halfSize);
  program_->setUniformValue("uFloorHeight", casters.floorHeight);
  program_->setUniformValue("uUnit", casters.unit);
  program_->setUniformValue("uCapsuleCount", int(count));
  if (count) {
    gl_->glUniform4fv(program_->uniformLocation("uCapsuleA"), GLsizei(count),
                      glm::value_ptr(casters.starts[0]));
    gl_->glUniform4fv(program_->uniformLocation("uCapsuleB"), GLsizei(count),
                      glm::value_ptr(casters.ends[0]));
  }
  gl_->glBindVertexArray(emptyVao_);
  gl_->glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  gl_->glBindVertexArray(0);
  gl_->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(previousFramebuffer));
  gl_->glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  if (scissor) gl_->glEnable(GL_SCISSOR_TEST);
  drawn_ = casters;
  drawnSquare_ = square;
  return square;
}

} // namespace twh::render
