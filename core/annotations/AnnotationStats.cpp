#include "core/annotations/AnnotationStats.h"

#include <map>

namespace twh {

std::vector<TierStats> annotationStats(const AnnotationDocument& document) {
  std::vector<TierStats> all;
  for (const Tier& tier : document.tiers()) {
    TierStats stats{tier.name, tier.intervals.size(), 0, {}};
    std::map<std::string, LabelStats> byLabel;
    for (const Interval& interval : tier.intervals) {
      stats.totalMs += interval.durationMs();
      LabelStats& label = byLabel[interval.label];
      label.label = interval.label;
      ++label.count;
      label.totalMs += interval.durationMs();
    }
    if (tier.vocabulary)
      for (const auto& entry : tier.vocabulary->entries) {
        const auto found = byLabel.find(entry);
        stats.labels.push_back(found == byLabel.end() ? LabelStats{entry, 0, 0} : found->second);
        if (found != byLabel.end()) byLabel.erase(found);
      }
    for (auto& [label, labelStats] : byLabel)
      stats.labels.push_back(std::move(labelStats));
    all.push_back(std::move(stats));
  }
  return all;
}

} // namespace twh
