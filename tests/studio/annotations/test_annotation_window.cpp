#include "app/studio/annotations/AnnotationEditor.h"
#include "app/studio/annotations/AnnotationPanel.h"
#include "app/studio/annotations/AnnotationTrack.h"
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/window/MainWindow.h"
#include "core/annotations/AnnotationJson.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/studio/StudioTestApp.h"

#include <QAction>
#include <QListWidget>
#include <QMouseEvent>
#include <QStatusBar>
#include <QTest>
#include <catch2/catch.hpp>

using namespace twh::studio;
using twh::Interval;
using twh::studio::test::environmentIn;
using twh::studio::test::processUntil;
using twh::studio::test::TempDir;

namespace {

/// A window showing a 6 s demo take, with no audio output.
struct Fixture {
  TempDir dir;
  twh::DemoTakePaths paths;
  MainWindow window;

  explicit Fixture(const std::string& name)
      : dir(name), paths(writeTake(dir.path())), window(environmentIn(dir)) {
    window.setQuietErrors(true);
    window.show();
    window.openPaths({QString::fromStdString(paths.bvh.string())});
    REQUIRE(processUntil([&] { return window.take() && !window.jobs().isRunning(); }));
  }

  static twh::DemoTakePaths writeTake(const std::filesystem::path& dir) {
    twh::DemoTakeOptions options;
    options.seconds = 6.0;
    auto paths = twh::writeDemoTake(dir, options);
    REQUIRE(paths.ok());
    return *paths;
  }

  AnnotationSession& session() { return window.annotations().session(); }
  TimelineView& timeline() { return window.timeline(); }

  /// The timeline row of the tier with this name.
  std::size_t rowOf(const QString& tierName) {
    for (std::size_t i = 0; i < timeline().trackCount(); ++i)
      if (dynamic_cast<const AnnotationTrack*>(&timeline().track(i)) &&
          timeline().track(i).title() == tierName)
        return i;
    FAIL("no timeline row for tier " << tierName.toStdString());
    return 0;
  }
  QPointF at(std::size_t row, double seconds) {
    return {timeline().widgetXOf(seconds), double(timeline().trackRect(row).center().y())};
  }
  void send(QEvent::Type type, QPointF position, Qt::MouseButtons buttons) {
    QMouseEvent event(type, position, timeline().mapToGlobal(position),
                      type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
                      Qt::NoModifier);
    QApplication::sendEvent(&timeline(), &event);
  }
  /// Presses at `from`, moves in eight steps to `to` and releases there.
  void drag(std::size_t row, double from, double to) {
    send(QEvent::MouseButtonPress, at(row, from), Qt::LeftButton);
    for (int step = 1; step <= 8; ++step)
      send(QEvent::MouseMove, at(row, from + (to - from) * step / 8.0), Qt::LeftButton);
    send(QEvent::MouseButtonRelease, at(row, to), Qt::NoButton);
  }
  void doubleClick(std::size_t row, double seconds) {
    send(QEvent::MouseButtonPress, at(row, seconds), Qt::LeftButton);
    send(QEvent::MouseButtonRelease, at(row, seconds), Qt::NoButton);
    send(QEvent::MouseButtonDblClick, at(row, seconds), Qt::LeftButton);
    send(QEvent::MouseButtonRelease, at(row, seconds), Qt::NoButton);
  }
  QAction& action(const QString& text) {
    for (QAction* a : window.findChildren<QAction*>())
      if (a->text().remove(QLatin1Char('&')).startsWith(text)) return *a;
    FAIL("no action " << text.toStdString());
    return *window.findChildren<QAction*>().front();
  }
  const std::vector<Interval>& intervals(std::size_t tier = 0) {
    return session().document().tier(tier).intervals;
  }
};

} // namespace

TEST_CASE("tiers from templates become timeline rows and their sidecar opens with the take",
          "[annotations][window]") {
  test::studioApp();
  Fixture f("ann-tiers");
  CHECK(f.session().sidecar() == twh::annotationSidecarPath(f.paths.bvh));
  const std::size_t takeRows = f.timeline().trackCount();
  f.window.annotations().panel().addTierFromTemplate("gesture phase");
  f.window.annotations().panel().addTierFromTemplate("gesture phase");
  f.window.annotations().panel().addTierFromTemplate("handedness");
  REQUIRE(f.timeline().trackCount() == takeRows + 3);
  CHECK(f.timeline().track(takeRows + 1).title() == "gesture phase 2");
  CHECK(f.window.annotations().panel().tierList().count() == 3);
  REQUIRE(f.session().renameTier(1, "gestures of B"));
  CHECK(f.timeline().track(takeRows + 1).title() == "gestures of B");
  f.action("Undo").trigger();
  f.action("Undo").trigger();
  CHECK(f.timeline().trackCount() == takeRows + 2);
  f.action("Redo").trigger();
  CHECK(f.timeline().trackCount() == takeRows + 3);

  // Autosaved; a new window on the same take reads the tiers back.
  const auto sidecar = f.session().sidecar();
  REQUIRE(processUntil(
      [&] {
        auto saved = twh::readAnnotationsJson(sidecar);
        return saved.ok() && *saved == f.session().document();
      },
      5000));
  f.window.close();
  MainWindow again(environmentIn(f.dir));
  again.openPaths({QString::fromStdString(f.paths.bvh.string())});
  REQUIRE(processUntil([&] { return again.take() && !again.jobs().isRunning(); }));
  CHECK(again.annotations().session().document().tiers().size() == 3);
  CHECK(again.timeline().trackCount() == takeRows + 3);
}

TEST_CASE("mouse drags on a tier create, resize and move intervals snapped to frames, one undo "
          "step each",
          "[annotations][window]") {
  test::studioApp();
  Fixture f("ann-mouse");
  f.window.annotations().panel().addTierFromTemplate("gesture phase");
  const std::size_t row = f.rowOf("gesture phase");
  int steps = f.session().undoStack().count();

  f.drag(row, 1.003, 2.004); // create: snapped to frames 90 and 180
  REQUIRE(f.intervals().size() == 1);
  CHECK(f.intervals()[0] == Interval{1000, 2000, {}, {}});
  CHECK(f.session().undoStack().count() == ++steps);
  CHECK(f.session().selectedInterval() == 0u);

  f.drag(row, 1.999, 2.5); // the end edge
  CHECK(f.intervals()[0] == Interval{1000, 2500, {}, {}});
  CHECK(f.session().undoStack().count() == ++steps);

  f.drag(row, 1.5, 2.0); // the body
  CHECK(f.intervals()[0] == Interval{1500, 3000, {}, {}});
  CHECK(f.session().undoStack().count() == ++steps);

  f.drag(row, 1.5, 1.501); // a click without a frame's movement changes nothing
  CHECK(f.session().undoStack().count() == steps);

  f.action("Undo").trigger();
  CHECK(f.intervals()[0] == Interval{1000, 2500, {}, {}});
  f.action("Undo").trigger();
  CHECK(f.intervals()[0] == Interval{1000, 2000, {}, {}});
  f.action("Redo").trigger();
  f.action("Redo").trigger();
  CHECK(f.intervals()[0] == Interval{1500, 3000, {}, {}});
}

TEST_CASE("an edge dragged into the next interval stops at the last valid place with a message",
          "[annotations][window]") {
  test::studioApp();
  Fixture f("ann-overlap");
  f.window.annotations().panel().addTierFromTemplate("gesture phase");
  const std::size_t row = f.rowOf("gesture phase");
  f.drag(row, 1.0, 2.0);
  f.drag(row, 3.0, 4.0);
  REQUIRE(f.intervals().size() == 2);
  f.drag(row, 2.0, 3.6);
  CHECK(f.intervals()[0].endMs <= 3000);
  CHECK(f.intervals()[0].endMs >= 2800);
  CHECK(f.intervals()[1] == Interval{3000, 4000, {}, {}});
  CHECK(f.session().lastRefusal().contains("overlap", Qt::CaseInsensitive));
  CHECK(f.window.statusBar()->currentMessage() == f.session().lastRefusal());
  f.drag(row, 3.5, 4.5); // an overlapping new interval is not created
  CHECK(f.intervals().size() == 2);
}

TEST_CASE("double-click labels from the vocabulary, Delete removes, I/O/Enter commit",
          "[annotations][window]") {
  test::studioApp();
  Fixture f("ann-keys");
  f.window.annotations().panel().addTierFromTemplate("gesture phase");
  std::vector<std::string> offered;
  f.window.annotations().setLabelPrompt(
      [&](const twh::Tier& tier, const Interval&) -> std::optional<std::string> {
        offered = tier.vocabulary->entries;
        return "stroke";
      });
  const std::size_t row = f.rowOf("gesture phase");
  f.drag(row, 1.0, 2.0);
  f.doubleClick(row, 1.5);
  REQUIRE(f.intervals().size() == 1);
  CHECK(f.intervals()[0].label == "stroke");
  CHECK(offered.size() == 5);

  f.window.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&f.window));
  f.window.transport().seek(4.2);
  QTest::keyClick(&f.window, Qt::Key_I);
  f.window.transport().seek(4.8);
  QTest::keyClick(&f.window, Qt::Key_O);
  QTest::keyClick(&f.window, Qt::Key_Return);
  REQUIRE(f.intervals().size() == 2);
  CHECK(f.intervals()[1] == Interval{4200, 4800, {}, {}});

  f.send(QEvent::MouseButtonPress, f.at(row, 1.5), Qt::LeftButton);
  f.send(QEvent::MouseButtonRelease, f.at(row, 1.5), Qt::NoButton);
  CHECK(f.session().selectedInterval() == 0u);
  QTest::keyClick(&f.window, Qt::Key_Delete);
  REQUIRE(f.intervals().size() == 1);
  CHECK(f.intervals()[0].startMs == 4200);
  QTest::keyClick(&f.window, Qt::Key_Z, Qt::ControlModifier);
  REQUIRE(f.intervals().size() == 2);
  CHECK(f.intervals()[0] == Interval{1000, 2000, "stroke", {}});

  QTest::keyClick(&f.window, Qt::Key_S, Qt::ControlModifier);
  auto saved = twh::readAnnotationsJson(f.session().sidecar());
  REQUIRE(saved.ok());
  CHECK(*saved == f.session().document());
}
