#pragma once

#include "app/studio/timeline/TimelineTrack.h"
#include "core/features/GemapsFraming.h"

#include <span>

namespace twh::studio {

/// A feature over time (loudness, alpha ratio) as a filled band between the per-pixel
/// minimum and maximum with a line through the per-pixel mean, on a value axis with gridded,
/// labelled ticks. The axis spans the data's range widened to round numbers (always
/// including 0 when `fromZero`). The values must outlive the track.
class FeatureCurveTrack final : public TimelineTrack {
public:
  FeatureCurveTrack(QString title, QString unit, std::span<const float> values, FramePeriod period,
                    QColor colour, bool fromZero);

  QString title() const override { return title_; }
  QString unit() const override { return unit_; }
  int preferredHeight() const override { return 70; }
  void paintScale(QPainter& painter, const QRect& header) const override;
  void paint(QPainter& painter, const QRect& area, const TimelineScale& scale) const override;

  double axisMin() const { return axisMin_; }
  double axisMax() const { return axisMax_; }
  double tickStep() const { return tickStep_; }

private:
  double yOf(double value, const QRect& area) const;

  QString title_;
  QString unit_;
  std::span<const float> values_;
  FramePeriod period_;
  QColor colour_;
  double axisMin_ = 0.0;
  double axisMax_ = 1.0;
  double tickStep_ = 0.5;
};

} // namespace twh::studio
