#pragma once

#include "core/Error.h"

#include <memory>

class QOpenGLShaderProgram;

namespace twh::render {

/// Compiles and links a vertex and a fragment shader (GLSL text, see ShaderSources.h) in
/// the current context; the error names the pair and carries the compiler's log.
Result<std::unique_ptr<QOpenGLShaderProgram>> buildProgram(const char* name, const char* vertex,
                                                           const char* fragment);

} // namespace twh::render
