#include "app/studio/timeline/TranscriptTrack.h"

#include <QPainter>
#include <algorithm>

namespace twh::studio {

void TranscriptTrack::paint(QPainter& painter, const QRect& area,
                            const TimelineScale& scale) const {
  const double visibleEnd = scale.timeAt(area.width());
  auto word = std::lower_bound(words_.begin(), words_.end(), scale.startSeconds,
                               [](const TranscriptWord& w, double t) { return w.endSeconds < t; });
  const QRect box = area.adjusted(0, 4, 0, -4);
  for (; word != words_.end() && word->startSeconds <= visibleEnd; ++word) {
    if (word->endSeconds < scale.startSeconds) continue;
    const double left = area.left() + scale.xOf(word->startSeconds);
    const double right = area.left() + scale.xOf(word->endSeconds);
    const QRectF rect(left, box.top(), std::max(1.0, right - left), box.height());
    painter.fillRect(rect, timelineColors::kWord);
    if (rect.width() > 12.0) {
      painter.setPen(timelineColors::kText);
      painter.drawText(rect.adjusted(3, 0, -2, 0), Qt::AlignLeft | Qt::AlignVCenter,
                       QString::fromStdString(word->text));
    }
  }
}

} // namespace twh::studio
