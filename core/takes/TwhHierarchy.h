#pragma once

#include <string_view>

namespace twh {

/// The HIERARCHY section of a real GENEA 2023 / TWH file (83 joints, 6 channels each, ZXY),
/// from resources/twh-skeleton-hierarchy.bvh, embedded at build time.
std::string_view twhHierarchyText();

} // namespace twh
