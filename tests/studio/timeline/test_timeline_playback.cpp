// The timeline as it is on screen during playback, read back from the X server (Xvfb).
#include "app/studio/timeline/TimelineView.h"
#include "tests/studio/StudioTestApp.h"

#include <QApplication>
#include <QImage>
#include <QPainter>
#include <QPixmap>
#include <QScreen>
#include <catch2/catch.hpp>

using namespace twh::studio;

namespace {

/// A row with something drawn under the playhead's path.
class StripesTrack final : public TimelineTrack {
public:
  QString title() const override { return QStringLiteral("stripes"); }
  void paintScale(QPainter&, const QRect&) const override {}
  void paint(QPainter& painter, const QRect& area, const TimelineScale& scale) const override {
    for (double t = 0.0; t < 60.0; t += 0.25)
      painter.fillRect(QRectF(area.left() + scale.xOf(t), area.top() + 10, 2, 20), Qt::yellow);
  }
};

QImage onScreen(QWidget& widget) {
  return widget.screen()
      ->grabWindow(widget.winId())
      .toImage()
      .convertToFormat(QImage::Format_RGB32);
}

} // namespace

TEST_CASE("the playhead leaves no trail on the ruler or the rows while it plays", "[timeline]") {
  test::studioApp();
  TimelineView view;
  view.resize(800, 200);
  view.setDuration(60.0);
  view.addTrack(std::make_unique<StripesTrack>());
  view.show();
  REQUIRE(test::processUntil([&] { return view.isVisible(); }));
  QApplication::processEvents();
  // Zoomed in so that each step of 2 s of playback at 30 updates a second moves a few pixels.
  view.zoomBy(4.0);
  for (int step = 0; step <= 60; ++step) {
    view.setPlayhead(step / 30.0);
    QApplication::processEvents();
  }
  QApplication::processEvents();
  const QImage played = onScreen(view);
  const QImage fresh = view.grab().toImage().convertToFormat(QImage::Format_RGB32);
  REQUIRE(played.size() == fresh.size());
  long differing = 0;
  for (int y = 0; y < fresh.height(); ++y)
    for (int x = 0; x < fresh.width(); ++x)
      differing += played.pixel(x, y) != fresh.pixel(x, y);
  CHECK(differing == 0);
}
