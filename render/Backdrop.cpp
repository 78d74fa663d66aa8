#include "render/Backdrop.h"

#include "render/ShaderProgram.h"
#include "render/ShaderSources.h"

#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QOpenGLShaderProgram>
#include <algorithm>
#include <glm/gtc/type_ptr.hpp>

namespace twh::render {
namespace {

/// Half the side of the floor square, in centimetres: it fades out well inside.
constexpr float kFloorHalfSizeCentimetres = 450.0f;

} // namespace

Backdrop::Backdrop() = default;
Backdrop::~Backdrop() = default;

Result<Done> Backdrop::initialize(QOpenGLExtraFunctions& gl) {
  auto background = buildProgram("background.vert + background.frag", shaders::kBackgroundVert,
                                 shaders::kBackgroundFrag);
  if (!background) return background.error();
  auto floor = buildProgram("floor.vert + floor.frag", shaders::kFloorVert, shaders::kFloorFrag);
  if (!floor) return floor.error();
  gl_ = &gl;
  background_ = std::move(background.value());
  floor_ = std::move(floor.value());
  gl_->glGenVertexArrays(1, &emptyVao_);
  return Done{};
}

void Backdrop::release() {
  if (!gl_) return;
  kept_.clear();
  gl_->glDeleteVertexArrays(1, &emptyVao_);
  emptyVao_ = 0;
  background_.reset();
  floor_.reset();
  gl_ = nullptr;
}

Backdrop::Kept& Backdrop::keep(std::span<const BackdropPane> panes) {
  Kept fresh{{panes.begin(), panes.end()}, nullptr, 0, 0, 0};
  if (kept_.size() < kCached) return kept_.emplace_back(std::move(fresh));
  Kept& oldest = *std::min_element(kept_.begin(), kept_.end(), [](const Kept& a, const Kept& b) {
    return a.lastUse < b.lastUse;
  });
  oldest = std::move(fresh);
  return oldest;
}

void Backdrop::drawPane(const BackdropKey& key, int x, int y) {
  gl_->glViewport(x, y, key.width, key.height);
  gl_->glScissor(x, y, key.width, key.height);
  gl_->glEnable(GL_SCISSOR_TEST);
  gl_->glDisable(GL_DEPTH_TEST);
  gl_->glDisable(GL_BLEND);
  gl_->glBindVertexArray(emptyVao_);
  background_->bind();
  background_->setUniformValue("uTop", 0.86f, 0.87f, 0.89f);
  background_->setUniformValue("uBottom", 0.64f, 0.65f, 0.67f);
  gl_->glDrawArrays(GL_TRIANGLES, 0, 3);
  if (key.floor) {
    const glm::mat4 viewProjection =
        key.camera.projection(float(key.width) / float(key.height)) * key.camera.view();
    floor_->bind();
    floor_->setUniformValue("uViewProjection",
                            QMatrix4x4(glm::value_ptr(glm::transpose(viewProjection))));
    floor_->setUniformValue("uCentre", key.floorCentre.x, key.floorCentre.y, key.floorCentre.z);
    floor_->setUniformValue("uHalfSize", kFloorHalfSizeCentimetres * key.unit);
    floor_->setUniformValue("uUnit", key.unit);
    const glm::vec3 floorColour{0.78f, 0.78f, 0.77f}, lineColour{0.60f, 0.61f, 0.62f}; // sRGB
    floor_->setUniformValue("uFloorColour", floorColour.x, floorColour.y, floorColour.z);
    floor_->setUniformValue("uLineColour", lineColour.x, lineColour.y, lineColour.z);
    gl_->glEnable(GL_BLEND);
    gl_->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    gl_->glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    gl_->glDisable(GL_BLEND);
  }
  gl_->glBindVertexArray(0);
  gl_->glDisable(GL_SCISSOR_TEST);
}

void Backdrop::build(Kept& kept) {
  int right = 0, top = 0;
  kept.x = kept.y = 1 << 30;
  for (const BackdropPane& pane : kept.panes) {
    kept.x = std::min(kept.x, pane.x), kept.y = std::min(kept.y, pane.y);
    right = std::max(right, pane.x + pane.key.width), top = std::max(top, pane.y + pane.key.height);
  }
  GLint target = 0;
  gl_->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  // With a depth buffer, as the frames have: llvmpipe draws into colour-only targets with
  // fixed-point arithmetic of its own, which rounds some pixels one level apart.
  QOpenGLFramebufferObjectFormat format;
  format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
  format.setInternalTextureFormat(GL_RGBA8);
  kept.image =
      std::make_unique<QOpenGLFramebufferObject>(QSize(right - kept.x, top - kept.y), format);
  kept.image->bind();
  gl_->glDisable(GL_SCISSOR_TEST);
  gl_->glClear(GL_COLOR_BUFFER_BIT); // the clear colour the frame was cleared with
  for (const BackdropPane& pane : kept.panes)
    drawPane(pane.key, pane.x - kept.x, pane.y - kept.y);
  gl_->glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));
  ++builds_;
}

void Backdrop::draw(std::span<const BackdropPane> panes) {
  if (!gl_ || panes.empty()) return;
  GLint samples = 0;
  gl_->glGetIntegerv(GL_SAMPLES, &samples);
  auto kept = std::find_if(kept_.begin(), kept_.end(), [&](const Kept& k) {
    return std::equal(k.panes.begin(), k.panes.end(), panes.begin(), panes.end());
  });
  // A multisampled frame's own backdrop differs from a copy of a single-sampled one by a
  // level here and there: it is drawn directly, as before there were copies.
  if (samples > 1 || kept == kept_.end()) {
    if (samples <= 1) keep(panes).lastUse = ++uses_;
    for (const BackdropPane& pane : panes)
      drawPane(pane.key, pane.x, pane.y);
    return;
  }
  kept->lastUse = ++uses_;
  if (!kept->image) build(*kept);
  // A blit with the scissor test on is drawn by Mesa as a textured rectangle, which llvmpipe
  // copies tile by tile (without the scissor it would map the target, waiting for it).
  const int width = kept->image->width(), height = kept->image->height();
  gl_->glScissor(kept->x, kept->y, width, height);
  gl_->glEnable(GL_SCISSOR_TEST);
  GLint target = 0;
  gl_->glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  gl_->glBindFramebuffer(GL_READ_FRAMEBUFFER, kept->image->handle());
  gl_->glBlitFramebuffer(0, 0, width, height, kept->x, kept->y, kept->x + width, kept->y + height,
                         GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_->glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(target));
  gl_->glDisable(GL_SCISSOR_TEST);
  ++copies_;
}

} // namespace twh::render
