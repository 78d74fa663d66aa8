#pragma once

#include "app/studio/timeline/TimelineTrack.h"
#include "core/takes/Transcript.h"

#include <span>

namespace twh::studio {

/// The words of a transcript as labelled boxes at their times; a word's text is shown
/// when its box is wide enough. The words must outlive the track.
class TranscriptTrack final : public TimelineTrack {
public:
  explicit TranscriptTrack(std::span<const TranscriptWord> words) : words_(words) {}

  QString title() const override { return QStringLiteral("Words"); }
  int preferredHeight() const override { return 30; }
  void paintScale(QPainter&, const QRect&) const override {}
  void paint(QPainter& painter, const QRect& area, const TimelineScale& scale) const override;

private:
  std::span<const TranscriptWord> words_;
};

} // namespace twh::studio
