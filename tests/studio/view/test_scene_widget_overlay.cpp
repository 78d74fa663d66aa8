#include "app/studio/annotations/AnnotationEditor.h"
#include "app/studio/take/TakeBrowser.h"
#include "app/studio/view/JointPicking.h"
#include "app/studio/view/SceneWidget.h"
#include "app/studio/window/MainWindow.h"
#include "core/annotations/TierTemplates.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/studio/StudioTestApp.h"

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QTreeWidget>
#include <catch2/catch.hpp>
#include <filesystem>
#include <glm/geometric.hpp>

using namespace twh::studio;
using twh::studio::test::environmentIn;
using twh::studio::test::processUntil;
using twh::studio::test::TempDir;

namespace {

struct OpenDemo {
  TempDir dir;
  MainWindow window;
  explicit OpenDemo(const std::string& name) : dir(name), window(environmentIn(dir)) {
    twh::studio::test::openDemoIn(window, dir);
  }
};

// Pixels of the annotation labels' text colour in the top right of the 3D view, as a grab
// of the whole window shows them.
int labelTextPixels(MainWindow& window) {
  const QImage grab = window.grab().toImage();
  const SceneWidget& view = window.viewport();
  const QPoint corner = view.mapTo(&window, QPoint(view.width(), 0));
  const QRect area(corner.x() - 360, corner.y(), 360, 90);
  int count = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QRgb p = grab.pixel(x, y);
      count +=
          qRed(p) > 225 && qGreen(p) > 205 && qGreen(p) < 250 && qBlue(p) > 130 && qBlue(p) < 200;
    }
  return count;
}

void moveMouse(SceneWidget& view, QPointF point) {
  QMouseEvent move(QEvent::MouseMove, point, view.mapToGlobal(point), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(&view, &move);
}

std::size_t jointNamed(const std::vector<std::string>& names, const std::string& name) {
  return std::size_t(std::find(names.begin(), names.end(), name) - names.begin());
}

/// Hovers the head of `character` of the view's scene and checks that the joint named is that
/// character's, on screen within the pick radius of the cursor.
void checkHoverNamesHead(SceneWidget& view, std::size_t character,
                         const std::vector<std::string>& names) {
  const auto& pose = view.scene().characters.at(character).pose;
  const std::size_t head = jointNamed(names, "b_head");
  REQUIRE(head < names.size());
  const glm::vec3 at =
      view.camera().project(glm::vec3(pose[head].translation), view.width(), view.height());
  moveMouse(view, QPointF(at.x, at.y));
  // The head or a face joint as near to the cursor: within the pick radius.
  const QString hovered = view.hoveredJoint();
  REQUIRE_FALSE(hovered.isEmpty());
  CHECK(view.hoveredCharacter() == int(character));
  const std::size_t index = jointNamed(names, hovered.toStdString());
  REQUIRE(index < names.size());
  const glm::vec3 picked =
      view.camera().project(glm::vec3(pose[index].translation), view.width(), view.height());
  CHECK(std::hypot(picked.x - at.x, picked.y - at.y) <= kJointPickRadiusPixels + 1.0f);
}

} // namespace

TEST_CASE("the label under the playhead shows in the 3D view and in window grabs",
          "[window][viewport]") {
  test::studioApp();
  OpenDemo demo("labels");
  MainWindow& window = demo.window;
  AnnotationSession& session = window.annotations().session();
  REQUIRE(session.addTier(*twh::tierFromTemplate("gesture phase")));
  REQUIRE(session.addTier(*twh::tierFromTemplate("handedness")));
  REQUIRE(session.addInterval(0, {1000, 2000, "stroke", ""}));
  REQUIRE(session.addInterval(1, {1500, 2500, "right", ""}));

  window.transport().seek(1.2);
  CHECK(window.viewport().annotationLabels() == QStringList{"gesture phase: stroke"});
  window.transport().seek(1.7);
  CHECK(window.viewport().annotationLabels() ==
        QStringList({"gesture phase: stroke", "handedness: right"}));
  CHECK(labelTextPixels(window) > 30);
  window.transport().seek(3.0);
  CHECK(window.viewport().annotationLabels().isEmpty());
  CHECK(labelTextPixels(window) < 5);

  // Playback updates it: playing from 0.8 s reaches the stroke within a second.
  window.transport().seek(0.8);
  CHECK(window.viewport().annotationLabels().isEmpty());
  window.transport().play();
  CHECK(processUntil([&] { return !window.viewport().annotationLabels().isEmpty(); }, 3000));
  window.transport().pause();
  // An edit under the playhead shows at once.
  session.undoStack().undo();
  session.undoStack().undo();
  CHECK(window.viewport().annotationLabels().isEmpty());
}

TEST_CASE("hovering a joint in the 3D view names it", "[window][viewport]") {
  test::studioApp();
  OpenDemo demo("hover");
  MainWindow& window = demo.window;
  SceneWidget& view = window.viewport();
  window.transport().seek(1.0);
  checkHoverNamesHead(view, 0, window.take()->motion.skeleton.names);

  moveMouse(view, QPointF(4, 4));
  CHECK(view.hoveredJoint().isEmpty());
  CHECK(view.hoveredCharacter() == -1);
}

TEST_CASE("a dyadic take shows both participants facing each other", "[window][viewport]") {
  test::studioApp();
  TempDir dir("dyad");
  // Two demo people named as the two participants of one TWH take.
  for (int n : {1, 2}) {
    twh::DemoTakeOptions options;
    options.seconds = 3.0;
    options.takeNumber = n;
    const auto paths = twh::writeDemoTake(dir.path(), options);
    REQUIRE(paths.ok());
    if (n == 2) {
      std::filesystem::rename(paths->bvh,
                              dir.path() / "take1_hasFingers_shallow102_scale_local.bvh");
      std::filesystem::rename(paths->wav, dir.path() / "take1_shallow102.wav");
    }
  }
  MainWindow window(environmentIn(dir));
  window.resize(1400, 900);
  window.show();
  window.openFolder(QString::fromStdString(dir.path().string()));
  REQUIRE(processUntil([&] {
    return window.take() && !window.jobs().isRunning() && !window.folderJobs().isRunning();
  }));
  CHECK(window.browser().takeRowCount() == 1);
  CHECK(window.browser().tree().topLevelItem(0)->childCount() == 2);
  REQUIRE(window.take()->partner);
  CHECK(window.take()->files.name == "take1 (deep101)");

  SceneWidget& view = window.viewport();
  REQUIRE(view.scene().characters.size() == 2);
  CHECK(view.preset() == twh::render::CameraPreset::Side);
  auto hips = [&](std::size_t character) {
    const glm::dvec3 p = view.scene().characters[character].pose.at(1).translation;
    return glm::dvec2(p.x, p.z);
  };
  // Both files stand on one spot; the studio puts the second 1.5 m in front of the first.
  CHECK(glm::distance(hips(0), hips(1)) == Approx(150.0).margin(1.0));
  const auto before = view.scene().characters[1].pose;
  window.transport().seek(2.0);
  CHECK(view.scene().characters[1].pose.at(1).translation != before.at(1).translation);
  CHECK(glm::distance(hips(0), hips(1)) > 100.0);

  // Hovering names the joints of both participants, the partner's marked as such.
  QString status;
  QObject::connect(&view, &SceneWidget::hoveredJointChanged,
                   [&](const QString& label) { status = label; });
  checkHoverNamesHead(view, 0, window.take()->motion.skeleton.names);
  CHECK_FALSE(status.contains("partner"));
  checkHoverNamesHead(view, 1, window.take()->partner->skeleton.names);
  CHECK(status == view.hoveredJoint() + " (partner)");
}
