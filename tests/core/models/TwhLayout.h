#pragma once

#include "core/models/ModelSpec.h"
#include "core/synthesis/SynthesisLayout.h"

// The TWH skeleton's layout, which the demo takes and the shipped models use.

namespace twh::test {

inline const SynthesisLayout& twhLayout() {
  return twhSynthesisSkeleton().layout;
}
inline constexpr std::size_t kInputDim = 184, kOutputDim = 136, kFingerJointCount = 32,
                             kFingertipCount = 10;

inline ModelSpec twhModelSpec(Architecture architecture, Preset preset) {
  return makeModelSpec(architecture, preset, kInputDim, kOutputDim);
}

} // namespace twh::test
