#include "app/studio/timeline/WaveformTrack.h"

#include <QPainter>
#include <QPen>
#include <QPolygonF>
#include <cmath>

namespace twh::studio {

WaveformTrack::WaveformTrack(const WaveformPyramid& pyramid, std::span<const float> samples,
                             int sampleRate)
    : pyramid_(pyramid), samples_(samples), sampleRate_(sampleRate) {}

void WaveformTrack::paintScale(QPainter& painter, const QRect& header) const {
  painter.setPen(timelineColors::kDimText);
  const QRect labels = header.adjusted(0, 2, -4, -2);
  painter.drawText(labels, Qt::AlignRight | Qt::AlignTop, QStringLiteral("+1"));
  painter.drawText(labels, Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("0"));
  painter.drawText(labels, Qt::AlignRight | Qt::AlignBottom, QStringLiteral("-1"));
}

void WaveformTrack::paint(QPainter& painter, const QRect& area, const TimelineScale& scale) const {
  const double middle = area.center().y() + 0.5;
  const double halfHeight = area.height() * 0.5 - 2.0;
  painter.setPen(timelineColors::kGrid);
  painter.drawLine(QPointF(area.left(), middle), QPointF(area.right(), middle));

  const double samplesPerPixel = double(sampleRate_) / scale.pixelsPerSecond;
  painter.setPen(timelineColors::kWaveform);
  if (samplesPerPixel < 1.0) {
    const auto first = std::int64_t(std::floor(scale.startSeconds * sampleRate_));
    const auto last = std::int64_t(std::ceil(scale.timeAt(area.width()) * sampleRate_)) + 1;
    QPolygonF line;
    for (std::int64_t s = std::max<std::int64_t>(first, 0);
         s < std::min<std::int64_t>(last, std::int64_t(samples_.size())); ++s)
      line << QPointF(area.left() + scale.xOf(double(s) / sampleRate_),
                      middle - samples_[std::size_t(s)] * halfHeight);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.drawPolyline(line);
    painter.setRenderHint(QPainter::Antialiasing, false);
    return;
  }
  // One column per device pixel, so a High-DPI screen shows the finer detail it can.
  const double ratio = painter.device() ? painter.device()->devicePixelRatioF() : 1.0;
  painter.setPen(QPen(timelineColors::kWaveform, 0.0));
  const int columns = int(std::lround(area.width() * ratio));
  for (int c = 0; c < columns; ++c) {
    const auto first = std::int64_t(std::floor(scale.timeAt(c / ratio) * sampleRate_));
    const auto end = std::int64_t(std::floor(scale.timeAt((c + 1) / ratio) * sampleRate_));
    const SampleRange range = pyramid_.range(first, std::max(end, first + 1));
    if (range.empty) continue;
    const double top = middle - range.max * halfHeight;
    const double bottom = middle - range.min * halfHeight;
    const double x = area.left() + (c + 0.5) / ratio;
    painter.drawLine(QPointF(x, top), QPointF(x, bottom));
  }
}

} // namespace twh::studio
