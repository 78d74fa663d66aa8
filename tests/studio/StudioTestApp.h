#pragma once

#include "app/studio/window/MainWindow.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/support/TempDir.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QThread>
#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <string>
#include <unistd.h>

namespace twh::studio::test {

/// The one QApplication of a test executable, made on first use so that listing the tests
/// needs no display. Without a display (the logic tests) Qt's offscreen platform is used.
/// Never destroyed: a QApplication torn down by the exit handlers crashes in Qt's post
/// routines.
inline QApplication& studioApp() {
  if (!qEnvironmentVariableIsSet("DISPLAY")) qputenv("QT_QPA_PLATFORM", "offscreen");
  static int argc = 1;
  static char name[] = "twh-studio-test";
  static char* argv[] = {name, nullptr};
  static QApplication* app = new QApplication(argc, argv);
  return *app;
}

/// Runs the event loop until `done` holds or `timeoutMs` passes; returns `done()`.
inline bool processUntil(const std::function<bool()>& done, int timeoutMs = 30000) {
  QElapsedTimer timer;
  timer.start();
  while (!done() && timer.elapsed() < timeoutMs) {
    QApplication::processEvents(QEventLoop::AllEvents, 10);
    QThread::msleep(1);
  }
  return done();
}

using twh::test::TempDir;

/// Settings and cache inside `dir` and no audio outputs (silent playback), so a test never
/// touches the user's files or sound device.
inline StudioEnvironment environmentIn(const TempDir& dir) {
  StudioEnvironment environment;
  environment.settingsFile = QString::fromStdString((dir.path() / "studio.ini").string());
  environment.cacheFolder = QString::fromStdString((dir.path() / "cache").string());
  return environment;
}

/// Writes a 4 s demo take into `dir`, shows `window` at `size` and opens the take, waiting
/// until it has loaded.
inline void openDemoIn(MainWindow& window, const TempDir& dir, QSize size = {1400, 900}) {
  DemoTakeOptions options;
  options.seconds = 4.0;
  const auto paths = writeDemoTake(dir.path(), options);
  REQUIRE(paths.ok());
  window.resize(size);
  window.show();
  window.openPaths({QString::fromStdString(paths->bvh.string())});
  REQUIRE(processUntil([&] { return window.take() && !window.jobs().isRunning(); }));
}

} // namespace twh::studio::test
