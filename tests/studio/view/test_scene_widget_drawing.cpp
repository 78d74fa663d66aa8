// How the 3D view draws: pipelined frames during playback, the playback benchmark's
// counts, and a clear message instead of a crash when no OpenGL context can be made.
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/view/SceneWidget.h"
#include "app/studio/window/MainWindow.h"
#include "app/studio/window/PlaybackBenchmark.h"
#include "render/Layout.h"
#include "tests/studio/StudioTestApp.h"

#include <QImage>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <optional>

using namespace twh::studio;
using twh::studio::test::environmentIn;
using twh::studio::test::openDemoIn;
using twh::studio::test::processUntil;
using twh::studio::test::studioApp;
using twh::studio::test::TempDir;

namespace {

QImage drawnAt(SceneWidget& view, std::int64_t frame) {
  view.setFrame(frame);
  view.repaint();
  return view.frameImage();
}

} // namespace

TEST_CASE("while pipelined each paint shows the frame asked for at the paint before, and "
          "leaving the pipeline shows the current frame") {
  studioApp();
  TempDir dir("pipelined-view");
  MainWindow window(environmentIn(dir));
  openDemoIn(window, dir, {1200, 800});
  SceneWidget& view = window.viewport();
  REQUIRE(view.glError().isEmpty());

  const QImage first = drawnAt(view, 60);
  const QImage second = drawnAt(view, 200);
  REQUIRE(first != second);
  REQUIRE(drawnAt(view, 60) == first); // the same frame draws the same pixels

  view.setPipelined(true);
  drawnAt(view, 200);
  CHECK(drawnAt(view, 60) == second);
  CHECK(drawnAt(view, 200) == first);
  view.setPipelined(false);
  view.repaint();
  CHECK(view.frameImage() == second);
}

TEST_CASE("playing the take pipelines the 3D view and pausing draws the current frame") {
  studioApp();
  TempDir dir("playing-view");
  MainWindow window(environmentIn(dir));
  openDemoIn(window, dir, {1200, 800});
  SceneWidget& view = window.viewport();
  window.transport().play();
  CHECK(view.pipelined());
  REQUIRE(processUntil([&] { return window.transport().time() > 0.5; }, 10000));
  window.transport().pause();
  CHECK_FALSE(view.pipelined());
  view.repaint();
  const QImage shown = view.frameImage();
  const std::int64_t frame = window.transport().frame();
  drawnAt(view, frame + 30);
  CHECK(drawnAt(view, frame) == shown);
}

TEST_CASE("the playback benchmark counts the frames the 3D view draws and the timeline's "
          "paints while the take plays, and ends with the frame rate line") {
  studioApp();
  TempDir dir("playback-benchmark");
  MainWindow window(environmentIn(dir));
  openDemoIn(window, dir, {1200, 800});
  PlaybackBenchmark benchmark(window, 1.0);
  std::optional<PlaybackBenchmark::Result> result;
  QObject::connect(&benchmark, &PlaybackBenchmark::finished,
                   [&](const PlaybackBenchmark::Result& r) { result = r; });
  benchmark.start();
  REQUIRE(window.transport().isPlaying());
  REQUIRE(processUntil([&] { return result.has_value(); }, 20000));
  CHECK_FALSE(window.transport().isPlaying());
  CHECK(result->seconds >= 0.99);
  // The 4 s take loops through the warm-up and the measured second; the view redraws on
  // every tick that moves to another frame.
  CHECK(result->sceneFrames >= 5);
  CHECK(result->timelinePaints >= 5);
  CHECK(result->sceneFps() == Approx(double(result->sceneFrames) / result->seconds));

  const QString report = PlaybackBenchmark::report(*result, QStringLiteral("single view"));
  const QStringList lines = report.trimmed().split('\n');
  REQUIRE(lines.size() == 4);
  CHECK(lines.front() == QStringLiteral("view: single view"));
  CHECK(lines.back() ==
        QStringLiteral("studio playback fps: %1").arg(result->sceneFps(), 0, 'f', 1));
}

TEST_CASE("without an OpenGL context the studio opens the take and the 3D view says why it "
          "is empty") {
  // Before the application exists: Qt's xcb platform then offers no OpenGL at all.
  qputenv("QT_XCB_GL_INTEGRATION", "none");
  studioApp();
  TempDir dir("no-opengl");
  MainWindow window(environmentIn(dir));
  openDemoIn(window, dir, {1200, 800});
  SceneWidget& view = window.viewport();
  view.repaint();
  CHECK(view.glError().contains(QStringLiteral("OpenGL 3.3")));
  CHECK(view.frameImage().isNull());
  // The rest of the window works: the timeline plays and the view keeps its message.
  window.transport().play();
  REQUIRE(processUntil([&] { return window.transport().time() > 0.2; }, 10000));
  window.transport().pause();
  CHECK(window.timeline().playhead() > 0.0);
  const QImage grab = window.grab().toImage();
  CHECK_FALSE(grab.isNull());
}

TEST_CASE("the hands inset shows both hands in the corner of a body view and leaves the rest "
          "of the view alone") {
  studioApp();
  TempDir dir("hands-inset");
  MainWindow window(environmentIn(dir));
  openDemoIn(window, dir, {1200, 800});
  SceneWidget& view = window.viewport();
  view.setPreset(twh::render::CameraPreset::Front);
  const QImage plain = drawnAt(view, 120);
  REQUIRE(view.views().size() == 1);

  view.setHandsInset(true);
  view.repaint();
  const QImage inset = view.frameImage();
  if (const char* keep = std::getenv("TWH_KEEP_PICTURES")) inset.save(QString(keep) + "/inset.png");
  const std::vector<twh::render::FrameView> views = view.views();
  REQUIRE(views.size() == 3); // the front view, then each hand in half of the corner
  const twh::render::Pane corner = twh::render::insetPane(views.front().area);
  CHECK(views[1].area.y == corner.y);
  CHECK(views[1].area.x + views[1].area.width <= views[2].area.x);
  CHECK(views[2].area.x + views[2].area.width == corner.x + corner.width);
  // Smoothing the body view's edges reads a few pixels into the corner.
  const int fxaaReach = 6;
  long changedInside = 0, changedOutside = 0;
  for (int y = 0; y < plain.height(); ++y)
    for (int x = 0; x < plain.width(); ++x) {
      const bool inside = x >= corner.x - fxaaReach && x < corner.x + corner.width &&
                          y >= corner.y - fxaaReach && y < corner.y + corner.height;
      (inside ? changedInside : changedOutside) += plain.pixel(x, y) != inset.pixel(x, y);
    }
  CHECK(changedOutside == 0);
  CHECK(changedInside > corner.width * corner.height / 4);
  // The inset follows the hands; the body view's still camera stays where it was.
  const QImage later = drawnAt(view, 300);
  CHECK(view.views().front().camera.position() == views.front().camera.position());
  CHECK(later.copy(corner.x, corner.y, corner.width, corner.height) !=
        inset.copy(corner.x, corner.y, corner.width, corner.height));

  view.setHandsInset(false);
  CHECK(drawnAt(view, 120) == plain);
  // A hand view is already the hands: no inset there.
  view.setHandsInset(true);
  view.setPreset(twh::render::CameraPreset::Hands);
  CHECK(view.views().size() == 2);
}
