#include "app/studio/export/ClipExportDialog.h"
#include "app/studio/timeline/TimelineView.h"
#include "app/studio/view/SceneWidget.h"
#include "app/studio/window/MainWindow.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/export/ExportProbe.h"
#include "tests/studio/StudioTestApp.h"

#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMouseEvent>
#include <QProgressDialog>
#include <QPushButton>
#include <QTest>
#include <catch2/catch.hpp>

using namespace twh::studio;
using twh::studio::test::environmentIn;
using twh::studio::test::processUntil;
using twh::studio::test::TempDir;

namespace {

struct Ended {
  bool done = false;
  QString error;
  bool cancelled = false;
};

struct ExportFixture {
  TempDir dir{"export"};
  MainWindow window{environmentIn(dir)};
  Ended ended;
  int progressReports = 0;
  ExportFixture() {
    twh::DemoTakeOptions options;
    options.seconds = 3.0;
    const auto paths = twh::writeDemoTake(dir.path(), options);
    REQUIRE(paths.ok());
    window.setQuietErrors(true);
    window.resize(1400, 900);
    window.show();
    window.openPaths({QString::fromStdString(paths->bvh.string())});
    REQUIRE(processUntil([&] { return window.take() && !window.jobs().isRunning(); }));
    QObject::connect(&window.clipExports(), &ClipExportJob::finished, &window,
                     [this](const QString&, const QString& error, bool cancelled) {
                       ended = {true, error, cancelled};
                     });
    QObject::connect(&window.clipExports(), &ClipExportJob::progress, &window,
                     [this](int, int) { ++progressReports; });
  }
  /// File > Export Clip's form, as the window opened it.
  ClipExportDialog& openDialog() {
    window.showExportDialog();
    // An earlier form may still wait for its deferred deletion.
    ClipExportDialog* dialog = nullptr;
    for (ClipExportDialog* candidate : window.findChildren<ClipExportDialog*>())
      if (candidate->isVisible()) dialog = candidate;
    REQUIRE(dialog != nullptr);
    return *dialog;
  }
  void fill(ClipExportDialog& dialog, double from, double to, int sizeIndex,
            const std::filesystem::path& out) {
    dialog.findChild<QDoubleSpinBox*>("from")->setValue(from);
    dialog.findChild<QDoubleSpinBox*>("to")->setValue(to);
    dialog.findChild<QComboBox*>("size")->setCurrentIndex(sizeIndex);
    dialog.findChild<QLineEdit*>("output")->setText(QString::fromStdString(out.string()));
  }
  bool waitForEnd() {
    return processUntil([&] { return ended.done && !window.clipExports().isRunning(); }, 120000);
  }
};

} // namespace

TEST_CASE("File > Export Clip exports the selected range as an MP4", "[window][export]") {
  test::studioApp();
  ExportFixture fixture;
  MainWindow& window = fixture.window;
  TimelineView& timeline = window.timeline();
  const int from = int(timeline.widgetXOf(0.5)), to = int(timeline.widgetXOf(1.5));
  QTest::mousePress(&timeline, Qt::LeftButton, {}, QPoint(from, 60));
  QMouseEvent move(QEvent::MouseMove, QPointF(to, 60), timeline.mapToGlobal(QPointF(to, 60)),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&timeline, &move);
  QTest::mouseRelease(&timeline, Qt::LeftButton, {}, QPoint(to, 60));
  REQUIRE(timeline.hasSelection());

  window.viewport().setPreset(twh::render::CameraPreset::Hands);
  ClipExportDialog& dialog = fixture.openDialog();
  // The form starts from the selection, the view's camera and a single view.
  const twh::exporter::ExportSettings defaults = dialog.settings();
  CHECK(defaults.from == Approx(timeline.selectionStart()).margin(1e-3));
  CHECK(defaults.to.value() == Approx(timeline.selectionEnd()).margin(1e-3));
  CHECK(defaults.layout == twh::exporter::ExportLayout::Single);
  CHECK(defaults.camera == twh::render::CameraPreset::Hands);
  CHECK(defaults.fps == 30.0);
  CHECK(defaults.out.extension() == ".mp4");
  CHECK_FALSE(defaults.burnInAnnotations); // the take has no tiers

  const auto out = fixture.dir.path() / "clip.mp4";
  fixture.fill(dialog, 0.0, 1.0, 0, out);
  dialog.accept();
  CHECK(window.findChild<QProgressDialog*>() != nullptr);
  REQUIRE(fixture.waitForEnd());
  CHECK(fixture.ended.error.isEmpty());
  CHECK_FALSE(fixture.ended.cancelled);
  CHECK(fixture.progressReports > 0);

  const nlohmann::json streams = probeStreams(out);
  REQUIRE(streams.size() == 2);
  const nlohmann::json& video = streams[0]["codec_type"] == "video" ? streams[0] : streams[1];
  const nlohmann::json& audio = streams[0]["codec_type"] == "video" ? streams[1] : streams[0];
  CHECK(video["codec_name"] == "h264");
  CHECK(video["width"] == 640);
  CHECK(video["height"] == 360);
  CHECK(video["avg_frame_rate"] == "30/1");
  CHECK(video["nb_read_frames"] == "30");
  CHECK(audio["codec_name"] == "aac");
  // The character is in the picture.
  CHECK(colouredShare(decodeFrame(out, 0.5), QRect(0, 0, 640, 360)) > 0.01);
}

TEST_CASE("a cancelled clip export leaves no file and a failed one says why", "[window][export]") {
  test::studioApp();
  ExportFixture fixture;
  MainWindow& window = fixture.window;
  const auto out = fixture.dir.path() / "long.mp4";
  ClipExportDialog& dialog = fixture.openDialog();
  fixture.fill(dialog, 0.0, 3.0, 1, out);
  dialog.accept();
  REQUIRE(processUntil([&] { return fixture.progressReports > 0 || fixture.ended.done; }, 60000));
  auto* progress = window.findChild<QProgressDialog*>();
  REQUIRE(progress != nullptr);
  auto* cancel = progress->findChild<QPushButton*>();
  REQUIRE(cancel != nullptr);
  CHECK(cancel->text() == "Cancel");
  cancel->click();
  REQUIRE(fixture.waitForEnd());
  CHECK(fixture.ended.cancelled);
  CHECK(fixture.ended.error.isEmpty());
  CHECK(fixture.progressReports < 90);
  // Neither the clip nor a temporary beside it.
  for (const auto& entry : std::filesystem::directory_iterator(fixture.dir.path()))
    CHECK(entry.path().filename().string().find("long") == std::string::npos);

  fixture.ended = {};
  ClipExportDialog& again = fixture.openDialog();
  fixture.fill(again, 0.0, 1.0, 0, fixture.dir.path() / "no-such-folder" / "clip.mp4");
  again.accept();
  REQUIRE(fixture.waitForEnd());
  CHECK_FALSE(fixture.ended.error.isEmpty());
  CHECK(window.lastError().startsWith("The clip could not be exported"));
  CHECK(window.lastError().contains("no-such-folder"));
}
