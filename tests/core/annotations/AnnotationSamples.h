#pragma once

#include "core/annotations/Annotations.h"

namespace twh::test {

/// A document using every feature: three template tiers (with a participant, labels from
/// the vocabularies, notes with commas, quotes and line breaks), a free tier with non-ASCII
/// and unlabelled intervals, and an empty tier.
AnnotationDocument richDocument();

} // namespace twh::test
