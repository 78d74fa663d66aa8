#include "app/studio/models/FingerErrorTrack.h"

#include "app/studio/models/ModelsPanel.h"
#include "app/studio/timeline/TimelineView.h"

#include <QPainter>
#include <algorithm>
#include <cmath>

namespace twh::studio {

FingerErrorTrack::FingerErrorTrack(QString model, double startSeconds,
                                   std::vector<double> errorPerSecond, QColor colour)
    : title_(QStringLiteral("Error %1").arg(model)), start_(startSeconds),
      errors_(std::move(errorPerSecond)), colour_(colour) {
  const double largest = errors_.empty() ? 0.0 : *std::max_element(errors_.begin(), errors_.end());
  axisMax_ = std::max(5.0, std::ceil(largest / 5.0) * 5.0);
}

void FingerErrorTrack::paintScale(QPainter& painter, const QRect& header) const {
  painter.setPen(timelineColors::kDimText);
  const QRect labels = header.adjusted(0, 1, -4, -1);
  painter.drawText(labels, Qt::AlignRight | Qt::AlignTop, QString::number(axisMax_, 'g', 3));
  painter.drawText(labels, Qt::AlignRight | Qt::AlignBottom, QStringLiteral("0"));
}

void FingerErrorTrack::paint(QPainter& painter, const QRect& area,
                             const TimelineScale& scale) const {
  QColor fill = colour_;
  fill.setAlpha(170);
  const double height = area.height() - 4.0;
  for (std::size_t i = 0; i < errors_.size(); ++i) {
    const double left = area.left() + scale.xOf(start_ + double(i));
    const double right = area.left() + scale.xOf(start_ + double(i) + 1.0);
    if (right < area.left() || left > area.right()) continue;
    const double bar = std::clamp(errors_[i] / axisMax_, 0.0, 1.0) * height;
    painter.fillRect(
        QRectF(left, area.bottom() - 1.0 - bar, std::max(1.0, right - left - 1.0), bar), fill);
  }
}

void addFingerErrorTracks(TimelineView& timeline, const ModelsPanel& models) {
  for (std::size_t i = 0; i < models.modelCount(); ++i)
    if (const auto result = models.result(i))
      timeline.addTrack(
          std::make_unique<FingerErrorTrack>(QString::fromStdString(models.model(i).name),
                                             result->motion->frameTimeAt(result->range.first),
                                             result->errorPerSecond, models.colour(i)));
}

} // namespace twh::studio
