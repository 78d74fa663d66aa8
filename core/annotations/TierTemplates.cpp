#include "core/annotations/TierTemplates.h"

#include <array>

namespace twh {

std::span<const TierTemplate> tierTemplates() {
  static const std::array<TierTemplate, 3> kTemplates = {
      TierTemplate{"gesture phase",
                   {"gesture phase", {"rest", "preparation", "stroke", "hold", "retraction"}}},
      TierTemplate{"handedness", {"handedness", {"left", "right", "both"}}},
      TierTemplate{"capture quality",
                   {"capture quality", {"occlusion", "marker swap", "finger dropout"}}},
  };
  return kTemplates;
}

std::optional<Tier> tierFromTemplate(std::string_view id) {
  for (const auto& tierTemplate : tierTemplates())
    if (tierTemplate.id == id) return Tier{std::string(id), {}, tierTemplate.vocabulary, {}};
  return std::nullopt;
}

} // namespace twh
