#pragma once

#include "core/Error.h"

#include <memory>

namespace twh::render {

/// An X display for OpenGL where there may be none: no Qt platform makes a GL context
/// without an X server here, so when DISPLAY is unset this starts `Xvfb :N -screen 0
/// 1280x800x24` on a free display number, waits for its socket and sets DISPLAY; the
/// server is stopped (and DISPLAY unset) when the object is destroyed. With DISPLAY set
/// it does nothing. Create it before the QGuiApplication and destroy it after.
class HeadlessDisplay {
public:
  /// Fails with what to install when Xvfb is missing, or when no server would start.
  static Result<std::unique_ptr<HeadlessDisplay>> ensure();
  ~HeadlessDisplay();
  HeadlessDisplay(const HeadlessDisplay&) = delete;
  HeadlessDisplay& operator=(const HeadlessDisplay&) = delete;

  /// Whether this object started a server (false when DISPLAY was already set).
  bool startedServer() const { return pid_ > 0; }
  /// The display number of the started server, -1 otherwise.
  int displayNumber() const { return number_; }

private:
  HeadlessDisplay() = default;
  int pid_ = -1;
  int number_ = -1;
};

} // namespace twh::render
