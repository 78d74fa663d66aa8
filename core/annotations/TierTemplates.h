#pragma once

#include "core/annotations/Annotations.h"

#include <span>
#include <string_view>

namespace twh {

/// A built-in tier layout offered when adding a tier: its default name and vocabulary.
struct TierTemplate {
  std::string_view id;
  Vocabulary vocabulary;
};

/// The built-in templates, in menu order: "gesture phase" (rest, preparation, stroke, hold,
/// retraction), "handedness" (left, right, both) and "capture quality" (occlusion, marker
/// swap, finger dropout).
std::span<const TierTemplate> tierTemplates();

/// An empty tier from the template with this id, named after it; nullopt for an unknown id.
std::optional<Tier> tierFromTemplate(std::string_view id);

} // namespace twh
