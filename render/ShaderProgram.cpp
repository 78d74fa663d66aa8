#include "render/ShaderProgram.h"

#include <QOpenGLShaderProgram>

namespace twh::render {

Result<std::unique_ptr<QOpenGLShaderProgram>> buildProgram(const char* name, const char* vertex,
                                                           const char* fragment) {
  auto program = std::make_unique<QOpenGLShaderProgram>();
  if (!program->addShaderFromSourceCode(QOpenGLShader::Vertex, vertex) ||
      !program->addShaderFromSourceCode(QOpenGLShader::Fragment, fragment) || !program->link())
    return Error{name, 0, "shader program failed: " + program->log().toStdString()};
  return program;
}

} // namespace twh::render
