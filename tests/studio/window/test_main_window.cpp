#include "app/studio/playback/PlaybackStatus.h"
#include "app/studio/take/InspectorPanel.h"
#include "app/studio/take/TakeBrowser.h"
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/view/SceneWidget.h"
#include "app/studio/window/AboutText.h"
#include "app/studio/window/MainWindow.h"
#include "app/studio/window/ShortcutsDialog.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/studio/StudioTestApp.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QRegularExpression>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using namespace twh::studio;
using twh::studio::test::environmentIn;
using twh::studio::test::processUntil;
using twh::studio::test::TempDir;

namespace {

bool waitForTake(MainWindow& window) {
  return processUntil([&] { return window.take() && !window.jobs().isRunning(); });
}

} // namespace

TEST_CASE("the demo take opens with its frames, duration and tracks", "[window]") {
  test::studioApp();
  TempDir dir("demo");
  MainWindow window(environmentIn(dir));
  window.show();
  window.openDemoTake();
  REQUIRE(waitForTake(window));
  REQUIRE(processUntil([&] { return !window.folderJobs().isRunning(); }));

  const auto take = window.take();
  CHECK(take->motion.frameCount == 5400);
  CHECK(take->motion.skeleton.jointCount() == 83);
  REQUIRE(take->audio);
  CHECK(take->durationSeconds() == Approx(60.0).margin(0.05));
  CHECK(window.transport().frameCount() == 5400);
  CHECK(window.transport().duration() == Approx(60.0).margin(0.05));
  CHECK(window.transport().fps() == 90.0);
  REQUIRE(window.timeline().trackCount() == 3);
  CHECK(window.timeline().track(0).title() == "Waveform");
  CHECK(window.timeline().track(1).unit() == "sone");
  CHECK(window.timeline().track(2).unit() == "dB");
  CHECK(window.inspector().fact("Frames") == "5400");
  CHECK(window.inspector().fact("Fingers").startsWith("captured"));
  CHECK(window.inspector().jointRowCount() == 83);
  CHECK(window.browser().takeRowCount() == 1);
  CHECK(window.playbackStatus().frameText() == "frame 0 / 5400");
  CHECK(window.playbackStatus().audioText().startsWith("Silent"));
  CHECK_FALSE(window.audioPlayback());
  REQUIRE(window.viewport().scene().characters.size() == 1);
  CHECK(window.viewport().glError().isEmpty());

  // The cache holds the take now: a second window opens it without generating.
  CHECK(std::filesystem::exists(dir.path() / "cache" / "demo" /
                                "take1_hasFingers_deep101_scale_local.bvh"));
}

TEST_CASE("clicking the timeline seeks, keys step frames, play advances", "[window]") {
  test::studioApp();
  TempDir dir("seek");
  MainWindow window(environmentIn(dir));
  window.resize(1400, 900);
  window.show();
  window.openDemoTake();
  REQUIRE(waitForTake(window));
  TimelineView& timeline = window.timeline();
  timeline.fitAll();
  const double target = 30.0;
  const int x = int(std::lround(timeline.widgetXOf(target)));
  QTest::mouseClick(&timeline, Qt::LeftButton, {}, QPoint(x, 100));
  CHECK(window.transport().time() == Approx(target).margin(1.0 / timeline.scale().pixelsPerSecond));
  CHECK(timeline.playhead() == Approx(window.transport().time()));

  // Xvfb has no window manager to activate the window; shortcuts need an active one.
  window.activateWindow();
  QApplication::setActiveWindow(&window);
  window.transport().seek(10.0);
  QTest::keyClick(&window, Qt::Key_Right);
  CHECK(window.transport().frame() == 901);
  QTest::keyClick(&window, Qt::Key_Left);
  QTest::keyClick(&window, Qt::Key_Left);
  CHECK(window.transport().frame() == 899);
  QTest::keyClick(&window, Qt::Key_Right, Qt::ShiftModifier);
  CHECK(window.transport().time() == Approx(899.0 / 90.0 + 1.0));
  CHECK(window.playbackStatus().timeText().startsWith("00:10.98"));

  // Drag selects a range that becomes the loop range.
  const int from = int(timeline.widgetXOf(20.0)), to = int(timeline.widgetXOf(25.0));
  QTest::mousePress(&timeline, Qt::LeftButton, {}, QPoint(from, 100));
  QMouseEvent move(QEvent::MouseMove, QPointF(to, 100), timeline.mapToGlobal(QPointF(to, 100)),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&timeline, &move);
  QTest::mouseRelease(&timeline, Qt::LeftButton, {}, QPoint(to, 100));
  REQUIRE(timeline.hasSelection());
  CHECK(window.transport().loopStart() == Approx(20.0).margin(0.2));
  CHECK(window.transport().loopEnd() == Approx(25.0).margin(0.2));

  window.transport().seek(5.0);
  QTest::keyClick(&window, Qt::Key_Space);
  REQUIRE(window.transport().isPlaying());
  QTest::qWait(1000);
  QTest::keyClick(&window, Qt::Key_Space);
  CHECK_FALSE(window.transport().isPlaying());
  CHECK(window.transport().time() > 5.8);
  CHECK(window.transport().time() < 6.6);
}

TEST_CASE("Ctrl+wheel zooms the timeline about the cursor", "[window]") {
  test::studioApp();
  TempDir dir("zoom");
  MainWindow window(environmentIn(dir));
  window.resize(1400, 900);
  window.show();
  window.openDemoTake();
  REQUIRE(waitForTake(window));
  TimelineView& timeline = window.timeline();
  timeline.fitAll();
  const double before = timeline.scale().pixelsPerSecond;
  const QPointF at(timeline.widgetXOf(40.0), 80);
  const double timeUnder = timeline.timeAtWidgetX(at.x());
  QWheelEvent wheel(at, timeline.mapToGlobal(at), {}, QPoint(0, 480), Qt::NoButton,
                    Qt::ControlModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&timeline, &wheel);
  CHECK(timeline.scale().pixelsPerSecond == Approx(before * std::pow(1.25, 4)));
  CHECK(timeline.timeAtWidgetX(at.x()) == Approx(timeUnder).margin(1e-6));
  timeline.fitAll();
  CHECK(timeline.scale().pixelsPerSecond == Approx(before));
}

TEST_CASE("a malformed BVH gives an error and leaves the window working", "[window]") {
  test::studioApp();
  TempDir dir("malformed");
  const auto bad = dir.path() / "broken.bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0\n";
  MainWindow window(environmentIn(dir));
  window.setQuietErrors(true);
  window.show();
  window.openPaths({QString::fromStdString(bad.string())});
  REQUIRE(processUntil([&] { return !window.jobs().isRunning(); }));
  CHECK_FALSE(window.take());
  CHECK(window.lastError().contains("broken.bvh"));
  window.openPaths({QString::fromStdString((dir.path() / "missing.bvh").string())});
  CHECK(window.lastError().contains("no such file"));
}

TEST_CASE("a take of another naming family shows its fingers and roles, which a roles file changes",
          "[window]") {
  test::studioApp();
  TempDir dir("roles");
  const auto bvh = dir.path() / "clip.bvh";
  std::filesystem::copy_file(
      std::filesystem::path(TWH_TEST_DATA) / "bvh" / "families" / "biovision.bvh", bvh);
  MainWindow window(environmentIn(dir));
  window.setQuietErrors(true);
  window.show();
  window.openPaths({QString::fromStdString(bvh.string())});
  REQUIRE(waitForTake(window));
  // Moving fingers, but nothing in the name says they were captured.
  CHECK(window.inspector().fact("Fingers").startsWith("moving (30 finger joints"));
  CHECK(window.inspector().fact("Fingers").contains("neither the file name nor metadata.csv"));
  // Biovision's LeftShoulder is the upper arm: its collar comes before it.
  CHECK(window.inspector().jointRole("LeftShoulder").toStdString() == "upper_arm, left");
  CHECK(window.inspector().jointRole("LeftFinger01").toStdString() == "finger: thumb 2, left");
  CHECK(window.take()->floor == Approx(0.0).margin(0.5));

  const auto roles = dir.path() / "clip.roles.json";
  std::ofstream(roles) << R"({"joints": [{"name": "Chest2", "role": "neck"}]})";
  window.openRolesFile(QString::fromStdString(roles.string()));
  REQUIRE(processUntil([&] { return !window.jobs().isRunning(); }));
  CHECK(window.inspector().jointRole("Chest2").toStdString() == "neck (from file)");

  std::ofstream(roles, std::ios::trunc) << R"({"joints": [{"name": "Tail", "role": "other"}]})";
  window.openRolesFile(QString::fromStdString(roles.string()));
  REQUIRE(processUntil([&] { return !window.jobs().isRunning(); }));
  CHECK(window.lastError().contains("clip.roles.json:1: the skeleton has no joint \"Tail\""));
  CHECK(window.inspector().jointRole("Chest2").toStdString() ==
        "neck (from file)"); // the take stays open
}

TEST_CASE("a cancelled load leaves the window as it was", "[window]") {
  test::studioApp();
  TempDir dir("cancel");
  twh::DemoTakeOptions options;
  options.seconds = 30.0;
  const auto paths = twh::writeDemoTake(dir.path(), options);
  REQUIRE(paths.ok());
  MainWindow window(environmentIn(dir));
  window.show();
  window.openPaths({QString::fromStdString(paths->bvh.string())});
  CHECK(window.playbackStatus().jobVisible());
  window.jobs().cancel();
  REQUIRE(processUntil([&] { return !window.jobs().isRunning(); }));
  CHECK_FALSE(window.take());
  CHECK_FALSE(window.playbackStatus().jobVisible());
}

TEST_CASE("a folder lists its takes and unpaired files and opens its first take", "[window]") {
  test::studioApp();
  TempDir dir("folder");
  for (int n : {1, 2}) {
    twh::DemoTakeOptions options;
    options.seconds = 3.0;
    options.takeNumber = n;
    options.fingers = n == 1;
    REQUIRE(twh::writeDemoTake(dir.path(), options).ok());
  }
  std::ofstream(dir.path() / "lonely_voice.wav") << "not paired";
  MainWindow window(environmentIn(dir));
  window.show();
  window.openFolder(QString::fromStdString(dir.path().string()));
  REQUIRE(processUntil([&] { return window.take() && !window.folderJobs().isRunning(); }));
  CHECK(window.browser().takeRowCount() == 2);
  CHECK(window.browser().unpairedCount() == 1);
  const QTreeWidgetItem* first = window.browser().tree().topLevelItem(0);
  CHECK(first->text(0) == "take1");
  CHECK(first->text(1) == "00:03");
  CHECK(first->text(3) == "yes");
  CHECK(first->text(4) == "yes");
  CHECK(window.browser().tree().topLevelItem(1)->text(3) == "no");
  CHECK(window.take()->files.name == "take1");
  REQUIRE(window.take()->audio);
}

TEST_CASE("the browser's Fingers column agrees with the Inspector once a take is opened",
          "[window]") {
  // Moving fingers are called captured only when the name says so.
  test::studioApp();
  TempDir dir("fingers-column");
  twh::DemoTakeOptions options;
  options.seconds = 3.0;
  const auto demo = twh::writeDemoTake(dir.path(), options);
  REQUIRE(demo.ok());
  // A model's output saved beside it (the name says nothing), and one saved under a
  // noFingers name: both move their fingers.
  fs::copy_file(demo->bvh, dir.path() / "synth_tcn.bvh");
  fs::copy_file(demo->bvh, dir.path() / "take2_noFingers_deep5_scale_local.bvh");
  MainWindow window(environmentIn(dir));
  window.show();
  window.openFolder(QString::fromStdString(dir.path().string()));
  REQUIRE(processUntil([&] { return window.take() && !window.folderJobs().isRunning(); }));
  const QTreeWidget& tree = window.browser().tree();
  REQUIRE(tree.topLevelItemCount() == 3);
  std::map<QString, const QTreeWidgetItem*> rows;
  for (int i = 0; i < tree.topLevelItemCount(); ++i)
    rows[tree.topLevelItem(i)->text(0)] = tree.topLevelItem(i);
  REQUIRE(rows.count("synth_tcn") == 1);
  // The folder opens its first take, synth_tcn: the name says nothing, the motion moves.
  REQUIRE(window.take()->files.bvh.filename() == "synth_tcn.bvh");
  CHECK(rows["synth_tcn"]->text(3) == "moving");
  CHECK(window.inspector().fact("Fingers").startsWith("moving ("));
  CHECK(window.inspector().fact("Fingers") == rows["synth_tcn"]->toolTip(3));
  // The others by their names until opened.
  CHECK(rows["take1"]->text(3) == "yes");
  CHECK(rows["take1"]->toolTip(3).contains("as the file name or metadata.csv says"));
  CHECK(rows["take2"]->text(3) == "no");

  window.openPaths({QString::fromStdString(demo->bvh.string())});
  REQUIRE(processUntil([&] {
    return window.take() && window.take()->files.name == "take1" && !window.jobs().isRunning();
  }));
  CHECK(rows["take1"]->text(3) == "yes");
  CHECK(rows["take1"]->toolTip(3).startsWith("captured ("));
  CHECK(window.inspector().fact("Fingers") == rows["take1"]->toolTip(3));

  window.openPaths(
      {QString::fromStdString((dir.path() / "take2_noFingers_deep5_scale_local.bvh").string())});
  REQUIRE(processUntil([&] {
    return window.take() && window.take()->files.name == "take2" && !window.jobs().isRunning();
  }));
  CHECK(rows["take2"]->text(3) == "moving");
  CHECK(window.inspector().fact("Fingers").contains("says no finger capture"));
  // What was seen stays on the rows the folder lists.
  CHECK(rows["synth_tcn"]->text(3) == "moving");
}

TEST_CASE("a GENEA main-agent BVH opened as a file pairs its interlocutor, as its folder does, "
          "and the browser lists that folder with the take marked",
          "[window]") {
  test::studioApp();
  TempDir dir("genea");
  twh::DemoTakeOptions options;
  options.seconds = 2.0;
  fs::create_directories(dir.path() / "demo");
  const auto demo = twh::writeDemoTake(dir.path() / "demo", options);
  REQUIRE(demo.ok());
  const fs::path split = dir.path() / "val";
  for (const char* role : {"main-agent", "interloctr"}) {
    fs::create_directories(split / role / "bvh");
    fs::copy_file(demo->bvh, split / role / "bvh" / "val_2023_v0_000_main-agent.bvh");
  }
  fs::rename(split / "interloctr" / "bvh" / "val_2023_v0_000_main-agent.bvh",
             split / "interloctr" / "bvh" / "val_2023_v0_000_interloctr.bvh");
  const fs::path main = split / "main-agent" / "bvh" / "val_2023_v0_000_main-agent.bvh";
  MainWindow window(environmentIn(dir));
  window.show();
  window.openPaths({QString::fromStdString(main.string())});
  REQUIRE(processUntil([&] {
    return window.take() && !window.jobs().isRunning() && !window.folderJobs().isRunning() &&
           window.browser().takeRowCount() > 0;
  }));
  REQUIRE(window.take()->partner);
  CHECK(window.take()->files.partnerBvh);
  CHECK(window.viewport().scene().characters.size() == 2);
  CHECK(fs::equivalent(window.browser().folder(), split));
  // The open take's row is the current one.
  const QTreeWidgetItem* current = window.browser().tree().currentItem();
  REQUIRE(current != nullptr);
  CHECK(current->font(0).bold());
}

TEST_CASE("a take without audio says so on the timeline", "[window]") {
  test::studioApp();
  TempDir dir("no-audio");
  twh::DemoTakeOptions options;
  options.seconds = 2.0;
  const auto paths = twh::writeDemoTake(dir.path(), options);
  REQUIRE(paths.ok());
  fs::remove(paths->wav);
  MainWindow window(environmentIn(dir));
  window.show();
  window.openPaths({QString::fromStdString(paths->bvh.string())});
  REQUIRE(waitForTake(window));
  CHECK_FALSE(window.take()->audio);
  REQUIRE(window.timeline().trackCount() == 1);
  CHECK(window.timeline().track(0).title() == "Audio");
}

TEST_CASE("the timeline dock's height is remembered", "[window]") {
  test::studioApp();
  TempDir dir("dock-height");
  const StudioEnvironment environment = environmentIn(dir);
  int chosen = 0;
  {
    MainWindow window(environment);
    window.show();
    QApplication::processEvents();
    auto* dock = window.findChild<QDockWidget*>("timelineDock");
    window.resizeDocks({dock}, {520}, Qt::Vertical);
    QApplication::processEvents();
    chosen = dock->height();
    CHECK(chosen > 450);
    window.close();
  }
  MainWindow window(environment);
  window.show();
  QApplication::processEvents();
  CHECK(std::abs(window.findChild<QDockWidget*>("timelineDock")->height() - chosen) <= 4);
}

TEST_CASE("window layout is restored, and a corrupt settings file is tolerated", "[window]") {
  test::studioApp();
  TempDir dir("settings");
  const StudioEnvironment environment = environmentIn(dir);
  {
    MainWindow window(environment);
    window.show();
    CHECK_FALSE(window.restoredLayout());
    window.findChild<QDockWidget*>("inspectorDock")->hide();
    window.close();
  }
  {
    MainWindow window(environment);
    window.show();
    CHECK(window.restoredLayout());
    CHECK(window.findChild<QDockWidget*>("inspectorDock")->isHidden());
    window.close();
  }
  {
    QFile file(environment.settingsFile);
    REQUIRE(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write("[window\x01\xff]\ngeometry=@ByteArray(\\x00garbage\nstate=[[[\nrecentFiles=7\n");
  }
  MainWindow window(environment);
  window.show();
  CHECK_FALSE(window.restoredLayout());
  CHECK(window.findChild<QDockWidget*>("timelineDock")->isVisible());
}

// Hidden (run by hand: TWH_STUDIO_LONG_TAKE=take.bvh test_main_window "[long]"): opens a long
// take and prints how long loading took and the longest the event loop went without
// running, which must stay far below the load time (the window never waits for a file).
TEST_CASE("a long take loads while the event loop keeps running", "[.long]") {
  const QByteArray bvh = qgetenv("TWH_STUDIO_LONG_TAKE");
  REQUIRE_FALSE(bvh.isEmpty());
  test::studioApp();
  TempDir dir("long");
  MainWindow window(environmentIn(dir));
  window.show();
  QElapsedTimer sinceTick;
  qint64 longestStall = 0;
  QTimer ticker;
  ticker.setInterval(5);
  QObject::connect(&ticker, &QTimer::timeout,
                   [&] { longestStall = std::max(longestStall, sinceTick.restart()); });
  // Showing the window compiles the shaders: settle first, then measure the load alone.
  processUntil([] { return false; }, 1500);
  QElapsedTimer load;
  load.start();
  sinceTick.start();
  ticker.start();
  window.openPaths({QString::fromLocal8Bit(bvh)});
  REQUIRE(processUntil([&] { return window.take() && !window.jobs().isRunning(); }, 300000));
  const qint64 loadMs = load.elapsed();
  ticker.stop();
  std::printf("long take: %zu frames, %.0f s of audio; loaded in %lld ms, longest event-loop "
              "stall %lld ms (%.1f%% of the load)\n",
              window.take()->motion.frameCount,
              window.take()->audio ? window.take()->audio->durationSeconds() : 0.0,
              static_cast<long long>(loadMs), static_cast<long long>(longestStall),
              100.0 * double(longestStall) / double(loadMs));
  CHECK(longestStall * 10 < loadMs);
}

TEST_CASE("the shortcuts help lists every action's keys and About names the versions", "[window]") {
  test::studioApp();
  TempDir dir("help");
  MainWindow window(environmentIn(dir));
  window.show();
  const QList<QAction*> actions = windowActions(window);
  const std::vector<ShortcutRow> rows = actionShortcutRows(actions);
  auto listed = [](const std::vector<ShortcutRow>& in, const QString& keys, const QString& text) {
    return std::any_of(in.begin(), in.end(), [&](const ShortcutRow& row) {
      return row.keys == keys && row.action == text;
    });
  };
  CHECK(listed(rows, "Space", "Play"));
  CHECK(listed(rows, "Ctrl+E", "Export Clip..."));
  CHECK(listed(rows, "Ctrl+Z", "Undo"));
  CHECK(listed(rows, "1", "Front"));
  CHECK(listed(rows, "6", "Left Hand"));
  CHECK(listed(rows, "W", "Wrist-Stabilised Hand Cameras"));
  CHECK(listed(rows, "Return", "Commit Interval"));
  CHECK(listed(rows, "Enter", "Commit Interval"));
  std::size_t shortcuts = 0;
  for (const QAction* action : actions)
    for (const QKeySequence& keys : action->shortcuts())
      shortcuts += !keys.isEmpty();
  CHECK(rows.size() == shortcuts);
  // An action added later is listed without touching the help.
  auto* extra = new QAction(QStringLiteral("Later Action"), &window);
  extra->setShortcut(QKeySequence(QStringLiteral("Ctrl+Alt+T")));
  window.addAction(extra);
  CHECK(listed(actionShortcutRows(windowActions(window)), "Ctrl+Alt+T", "Later Action"));

  QAction* help = nullptr;
  for (QAction* action : actions)
    if (action->text() == "&Keyboard Shortcuts") help = action;
  REQUIRE(help != nullptr);
  help->trigger();
  auto* dialog = window.findChild<ShortcutsDialog*>();
  REQUIRE(dialog != nullptr);
  // Every key and mouse binding once, under a heading per task (five), in task order.
  const QTableWidget& table = dialog->table();
  CHECK(std::size_t(table.rowCount()) == shortcuts + 1 + mouseBindingRows().size() + 5);
  QStringList headings;
  QString task;
  std::map<QString, QString> taskOfAction;
  for (int r = 0; r < table.rowCount(); ++r) {
    if (table.columnSpan(r, 0) == 3) {
      headings << (task = table.item(r, 0)->text());
      continue;
    }
    taskOfAction[table.item(r, 1)->text()] = task;
  }
  CHECK(headings == QStringList{"Playback", "View", "Annotation", "Files", "Help"});
  CHECK(taskOfAction["Play"] == "Playback");
  CHECK(taskOfAction["Seek"] == "Playback");
  CHECK(taskOfAction["Front"] == "View");
  CHECK(taskOfAction["Orbit"] == "View");
  CHECK(taskOfAction["Commit Interval"] == "Annotation");
  CHECK(taskOfAction["Create, move or resize an interval"] == "Annotation");
  CHECK(taskOfAction["Export Clip..."] == "Files");
  CHECK(taskOfAction["Keyboard Shortcuts"] == "Help");

  REQUIRE(processUntil([&] { return !window.viewport().glDescription().isEmpty(); }));
  const QString about = aboutText(window.viewport().glDescription());
  CHECK(about.contains(QStringLiteral("Qt</td><td>%1").arg(qVersion())));
  CHECK(about.contains(QRegularExpression("libtorch</td><td>\\d+\\.\\d+")));
  CHECK(about.contains(QRegularExpression("FFmpeg</td><td>\\d+\\.\\d+")));
  CHECK(about.contains(QRegularExpression("Assimp</td><td>\\d+\\.\\d+")));
  CHECK(about.contains(window.viewport().glDescription().toHtmlEscaped()));
}
