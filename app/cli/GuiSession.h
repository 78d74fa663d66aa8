#pragma once

#include "render/HeadlessDisplay.h"

#include <QGuiApplication>
#include <memory>
#include <optional>

namespace twh::cli {

/// What an OpenGL command needs: an X display (a private Xvfb when DISPLAY is unset) and
/// a QGuiApplication on it, torn down in the reverse order.
struct GuiSession {
  std::unique_ptr<render::HeadlessDisplay> display;
  std::unique_ptr<QGuiApplication> application;
  ~GuiSession() { application.reset(); }
};

/// Starts the session, or prints why it cannot (what to install) and returns nullptr.
std::unique_ptr<GuiSession> startGuiSession();

} // namespace twh::cli
