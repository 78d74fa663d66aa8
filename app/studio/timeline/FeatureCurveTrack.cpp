#include "app/studio/timeline/FeatureCurveTrack.h"

#include <QPainter>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace twh::studio {

namespace {

// 1, 2 or 5 times a power of ten, at least `rough`.
double niceStep(double rough) {
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  for (double mantissa : {1.0, 2.0, 5.0})
    if (mantissa * decade >= rough) return mantissa * decade;
  return 10.0 * decade;
}

} // namespace

FeatureCurveTrack::FeatureCurveTrack(QString title, QString unit, std::span<const float> values,
                                     FramePeriod period, QColor colour, bool fromZero)
    : title_(std::move(title)), unit_(std::move(unit)), values_(values), period_(period),
      colour_(colour) {
  double lo = 0.0;
  double hi = 0.0;
  if (!values.empty()) {
    const auto [minIt, maxIt] = std::minmax_element(values.begin(), values.end());
    lo = fromZero ? std::min(0.0, double(*minIt)) : double(*minIt);
    hi = fromZero ? std::max(0.0, double(*maxIt)) : double(*maxIt);
  }
  if (hi - lo < 1e-6) hi = lo + 1.0;
  tickStep_ = niceStep((hi - lo) / 2.0);
  axisMin_ = std::floor(lo / tickStep_) * tickStep_;
  axisMax_ = std::ceil(hi / tickStep_) * tickStep_;
}

double FeatureCurveTrack::yOf(double value, const QRect& area) const {
  const double top = area.top() + 3.0;
  const double height = area.height() - 6.0;
  return top + (axisMax_ - value) / (axisMax_ - axisMin_) * height;
}

void FeatureCurveTrack::paintScale(QPainter& painter, const QRect& header) const {
  painter.setPen(timelineColors::kDimText);
  const QFontMetrics metrics = painter.fontMetrics();
  for (double tick = axisMin_; tick <= axisMax_ + tickStep_ * 1e-6; tick += tickStep_) {
    const int y = int(std::lround(yOf(tick, header)));
    const QString label = QString::number(tick, 'g', 4);
    const int top =
        std::clamp(y - metrics.ascent() / 2, header.top(), header.bottom() - metrics.height());
    painter.drawText(QRect(header.left(), top, header.width() - 4, metrics.height()),
                     Qt::AlignRight | Qt::AlignTop, label);
  }
}

void FeatureCurveTrack::paint(QPainter& painter, const QRect& area,
                              const TimelineScale& scale) const {
  painter.setPen(timelineColors::kGrid);
  for (double tick = axisMin_; tick <= axisMax_ + tickStep_ * 1e-6; tick += tickStep_) {
    const double y = yOf(tick, area);
    painter.drawLine(QPointF(area.left(), y), QPointF(area.right(), y));
  }
  if (values_.empty()) return;

  const double framesPerSecond = 1.0 / period_.seconds();
  const auto count = std::int64_t(values_.size());
  QPolygonF meanLine;
  QColor band = colour_;
  band.setAlpha(90);
  for (int x = 0; x < area.width(); ++x) {
    auto first = std::int64_t(std::floor(scale.timeAt(x) * framesPerSecond));
    auto end = std::int64_t(std::floor(scale.timeAt(x + 1) * framesPerSecond));
    first = std::max<std::int64_t>(first, 0);
    end = std::min(std::max(end, first + 1), count);
    if (first >= end) continue;
    float lo = values_[std::size_t(first)];
    float hi = lo;
    double sum = 0.0;
    for (std::int64_t i = first; i < end; ++i) {
      const float v = values_[std::size_t(i)];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      sum += v;
    }
    const double px = area.left() + x + 0.5;
    if (end - first > 1) {
      painter.setPen(band);
      painter.drawLine(QPointF(px, yOf(hi, area)), QPointF(px, yOf(lo, area)));
    }
    meanLine << QPointF(px, yOf(sum / double(end - first), area));
  }
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setPen(QPen(colour_, 1.2));
  painter.drawPolyline(meanLine);
  painter.setRenderHint(QPainter::Antialiasing, false);
}

} // namespace twh::studio
