#pragma once

#include "core/annotations/Annotations.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace twh {

/// How often one label occurs on a tier and for how long in total.
struct LabelStats {
  std::string label; ///< empty for unlabelled intervals
  std::size_t count = 0;
  std::int64_t totalMs = 0;
};

/// Count and total duration of one tier, and the same per label: the vocabulary's entries
/// first in its order (unused ones with count 0), then other labels in byte order.
struct TierStats {
  std::string name;
  std::size_t count = 0;
  std::int64_t totalMs = 0;
  std::vector<LabelStats> labels;
};

/// The statistics of every tier, in document order.
std::vector<TierStats> annotationStats(const AnnotationDocument& document);

} // namespace twh
