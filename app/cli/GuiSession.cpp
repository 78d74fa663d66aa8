#include "app/cli/GuiSession.h"

#include "render/HeapRetention.h"

#include <iostream>

namespace twh::cli {

std::unique_ptr<GuiSession> startGuiSession() {
  auto display = render::HeadlessDisplay::ensure();
  if (!display) {
    std::cerr << "twh: " << display.error().text() << "\n";
    return nullptr;
  }
  auto session = std::make_unique<GuiSession>();
  session->display = std::move(display.value());
  render::retainHeapBetweenFrames();
  static int argc = 1;
  static char name[] = "twh";
  static char* argv[] = {name, nullptr};
  session->application = std::make_unique<QGuiApplication>(argc, argv);
  return session;
}

} // namespace twh::cli
