#pragma once

#include <QString>

namespace twh::studio {

/// The About box's text (HTML): the application's version and the versions of what it runs
/// on: Qt (at run time and at build time), libtorch, FFmpeg, Assimp and the OpenGL renderer
/// that `glDescription` names (empty: not known yet).
QString aboutText(const QString& glDescription);

} // namespace twh::studio
