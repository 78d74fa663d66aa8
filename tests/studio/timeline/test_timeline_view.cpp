#include "app/studio/timeline/TimelineView.h"
#include "app/studio/timeline/WaveformPyramid.h"
#include "app/studio/timeline/WaveformTrack.h"
#include "app/studio/view/JointPicking.h"
#include "tests/studio/StudioTestApp.h"

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>
#include <catch2/catch.hpp>
#include <cmath>
#include <numeric>

using namespace twh::studio;

namespace {

/// A read-only row that records the presses it gets.
class RecordingTrack final : public TimelineTrack {
public:
  RecordingTrack(QString title, int* presses) : title_(std::move(title)), presses_(presses) {}
  QString title() const override { return title_; }
  int preferredHeight() const override { return 50; }
  void paintScale(QPainter&, const QRect&) const override {}
  void paint(QPainter&, const QRect&, const TimelineScale&) const override {}
  bool mousePress(double, double) override {
    ++*presses_;
    return false;
  }

private:
  QString title_;
  int* presses_;
};

void sendWheel(TimelineView& view, QPoint at, QPoint delta, Qt::KeyboardModifiers modifiers) {
  QWheelEvent wheel(at, view.mapToGlobal(at), {}, delta, Qt::NoButton, modifiers, Qt::NoScrollPhase,
                    false);
  QApplication::sendEvent(&view, &wheel);
}

struct TenRows {
  std::vector<int> presses = std::vector<int>(10, 0);
  TimelineView view;
  TenRows() {
    view.resize(800, 300);
    view.show();
    view.setDuration(60.0);
    for (int i = 0; i < 10; ++i)
      view.addTrack(std::make_unique<RecordingTrack>(QStringLiteral("row %1").arg(i), &presses[i]));
  }
  int viewportHeight() const {
    return view.height() - TimelineView::kRulerHeight -
           view.findChildren<QScrollBar*>()[0]->sizeHint().height();
  }
};

} // namespace

TEST_CASE("rows taller than the timeline scroll vertically under a fixed ruler", "[timeline]") {
  test::studioApp();
  TenRows rows;
  TimelineView& view = rows.view;
  const int viewport = rows.viewportHeight();
  REQUIRE(view.maxVerticalOffset() == 10 * 50 - viewport);
  // The vertical bar takes its width from the time area.
  CHECK(view.contentWidth() < 800 - TimelineView::kHeaderWidth);
  CHECK(view.trackRect(0).top() == TimelineView::kRulerHeight);

  // A notch down scrolls the rows up; the header column moves with them (trackRect is the
  // row both are painted in), the ruler does not.
  const QPoint middle(400, 150);
  sendWheel(view, middle, QPoint(0, -120), Qt::NoModifier);
  const int step = view.verticalOffset();
  CHECK(step == QApplication::wheelScrollLines() * 20);
  CHECK(view.trackRect(0).top() == TimelineView::kRulerHeight - step);
  CHECK(view.trackRect(9).bottom() == TimelineView::kRulerHeight - step + 10 * 50 - 1);
  CHECK(view.scale().startSeconds == 0.0);

  // Clicks reach the row now under the cursor; the last row can be scrolled into view.
  view.setVerticalOffset(1000000);
  CHECK(view.verticalOffset() == view.maxVerticalOffset());
  const QRect last = view.trackRect(9);
  CHECK(last.bottom() == TimelineView::kRulerHeight + viewport - 1);
  QMouseEvent press(QEvent::MouseButtonPress, QPointF(400, last.center().y()),
                    view.mapToGlobal(QPointF(400, last.center().y())), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &press);
  CHECK(rows.presses[9] == 1);
  // A press on the ruler goes to no row, even the one scrolled under it.
  QMouseEvent onRuler(QEvent::MouseButtonPress, QPointF(400, 5), view.mapToGlobal(QPointF(400, 5)),
                      Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &onRuler);
  CHECK(std::accumulate(rows.presses.begin(), rows.presses.end(), 0) == 1);

  view.ensureTrackVisible(0);
  CHECK(view.verticalOffset() == 0);
  view.ensureTrackVisible(8);
  CHECK(view.trackRect(8).bottom() == TimelineView::kRulerHeight + viewport - 1);
}

TEST_CASE("Shift+wheel scrolls time and Ctrl+wheel zooms it without scrolling rows", "[timeline]") {
  test::studioApp();
  TenRows rows;
  TimelineView& view = rows.view;
  sendWheel(view, QPoint(400, 150), QPoint(0, 480), Qt::ControlModifier);
  const double zoomed = view.scale().pixelsPerSecond;
  CHECK(zoomed == Approx(TimelineScale::fitting(60.0, view.contentWidth()).pixelsPerSecond *
                         std::pow(1.25, 4)));
  CHECK(view.verticalOffset() == 0);
  const double start = view.scale().startSeconds;
  sendWheel(view, QPoint(400, 150), QPoint(0, -120), Qt::ShiftModifier);
  CHECK(view.scale().startSeconds == Approx(start + 120.0 / zoomed));
  CHECK(view.scale().pixelsPerSecond == zoomed);
  CHECK(view.verticalOffset() == 0);
  // A sideways wheel (touchpads, and Shift on some platforms) scrolls time too.
  sendWheel(view, QPoint(400, 150), QPoint(60, 0), Qt::NoModifier);
  CHECK(view.scale().startSeconds == Approx(start + 60.0 / zoomed));
  CHECK(view.verticalOffset() == 0);
}

TEST_CASE("rows that fit have no vertical scrolling and share the spare height", "[timeline]") {
  test::studioApp();
  TimelineView view;
  view.resize(800, 400);
  view.show();
  view.setDuration(10.0);
  int presses = 0;
  view.addTrack(std::make_unique<RecordingTrack>(QStringLiteral("a"), &presses));
  view.addTrack(std::make_unique<RecordingTrack>(QStringLiteral("b"), &presses));
  CHECK(view.maxVerticalOffset() == 0);
  CHECK(view.contentWidth() == 800 - TimelineView::kHeaderWidth);
  view.setVerticalOffset(50);
  CHECK(view.verticalOffset() == 0);
  CHECK(view.trackRect(0).height() == view.trackRect(1).height());
  CHECK(view.trackRect(0).height() > 100);
}

TEST_CASE("a click on a row's header folds it, and it stays folded when rows are made again",
          "[timeline]") {
  test::studioApp();
  TenRows rows;
  const int open = rows.view.trackRect(2).height();
  const QPoint header(20, rows.view.trackRect(2).center().y());
  QMouseEvent press(QEvent::MouseButtonPress, header, rows.view.mapToGlobal(header), Qt::LeftButton,
                    Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&rows.view, &press);
  CHECK(rows.view.collapsed(QStringLiteral("row 2")));
  CHECK(rows.view.trackRect(2).height() == TimelineView::kCollapsedHeight);
  CHECK(rows.view.trackRect(3).height() == open);
  CHECK(rows.presses[2] == 0); // a header click is not a press on the row's data
  rows.view.clearTracks();
  for (int i = 0; i < 10; ++i)
    rows.view.addTrack(
        std::make_unique<RecordingTrack>(QStringLiteral("row %1").arg(i), &rows.presses[i]));
  CHECK(rows.view.trackRect(2).height() == TimelineView::kCollapsedHeight);
  const QPoint again(20, rows.view.trackRect(2).center().y());
  QMouseEvent second(QEvent::MouseButtonPress, again, rows.view.mapToGlobal(again), Qt::LeftButton,
                     Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&rows.view, &second);
  CHECK_FALSE(rows.view.collapsed(QStringLiteral("row 2")));
}

TEST_CASE("the waveform draws a column per device pixel", "[timeline][hidpi]") {
  // 1 s at 1600 Hz drawn 100 logical pixels wide at ratio 2: 8 samples a device column.
  // The first half of each logical pixel is silent, the second half loud (+-0.9).
  std::vector<float> samples(1600, 0.0f);
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (i % 16 >= 8) samples[i] = i % 2 ? 0.9f : -0.9f;
  const WaveformPyramid pyramid(samples);
  const WaveformTrack track(pyramid, samples, 1600);
  const TimelineScale scale = TimelineScale::fitting(1.0, 100.0);

  auto render = [&](double ratio) {
    QImage image(int(100 * ratio), int(60 * ratio), QImage::Format_RGB32);
    image.setDevicePixelRatio(ratio);
    image.fill(Qt::black);
    QPainter painter(&image);
    track.paint(painter, QRect(0, 0, 100, 60), scale);
    return image;
  };
  // Rows near the top are reached only by loud columns.
  auto lit = [](const QImage& image, int x) {
    return qBlue(image.pixel(x, image.height() / 8)) > 100;
  };
  const QImage sharp = render(2.0);
  for (int x = 20; x < 40; x += 2) {
    CHECK_FALSE(lit(sharp, x));
    CHECK(lit(sharp, x + 1));
  }
  const QImage plain = render(1.0);
  for (int x = 10; x < 20; ++x)
    CHECK(lit(plain, x));
}

TEST_CASE("hover picks the nearest joint on screen within the radius", "[viewport]") {
  twh::render::Camera camera;
  camera.target = {0.0f, 0.0f, 0.0f};
  camera.distance = 300.0f;
  camera.pitch = 0.0f;
  std::vector<twh::Transform> pose(3);
  pose[0].translation = {0.0, 0.0, 0.0};
  pose[1].translation = {10.0, 0.0, 0.0};
  pose[2].translation = {0.0, 0.0, 400.0}; // behind the camera
  const glm::vec3 centre = camera.project({0.0f, 0.0f, 0.0f}, 640, 480);
  const glm::vec3 right = camera.project({10.0f, 0.0f, 0.0f}, 640, 480);
  REQUIRE(right.x - centre.x > 3 * kJointPickRadiusPixels);
  const glm::vec2 c(centre.x, centre.y);
  CHECK(pickJoint(pose, camera, 640, 480, c) == std::optional<std::size_t>(0));
  CHECK(pickJoint(pose, camera, 640, 480, c + glm::vec2(kJointPickRadiusPixels - 1, 0)) ==
        std::optional<std::size_t>(0));
  CHECK_FALSE(pickJoint(pose, camera, 640, 480, c + glm::vec2(0, kJointPickRadiusPixels + 1)));
  CHECK(pickJoint(pose, camera, 640, 480, glm::vec2(right.x - 2, right.y)) ==
        std::optional<std::size_t>(1));
  // The joint behind the camera projects somewhere, but is never picked.
  const glm::vec3 behind = camera.project({0.0f, 0.0f, 400.0f}, 640, 480);
  const auto picked = pickJoint(pose, camera, 640, 480, glm::vec2(behind.x, behind.y));
  CHECK(picked != std::optional<std::size_t>(2));
}
