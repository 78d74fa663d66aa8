#pragma once

#include "core/motion/BvhReader.h"
#include "core/motion/Resample.h"
#include "core/synthesis/Retargeting.h"
#include "core/takes/DemoTakeGenerator.h"

#include <catch2/catch.hpp>
#include <filesystem>

// Takes of the Mixamo-named skeleton of tests/data/bvh/families/mixamo.bvh with moving
// fingers: generated demo takes (TWH skeleton) resampled and retargeted onto it.

namespace twh::test {

inline std::filesystem::path familyFile(const char* name) {
  return std::filesystem::path(TWH_TEST_DATA) / "bvh" / "families" / name;
}

/// The skeleton of mixamo.bvh (with its channels) and its layout.
inline const SynthesisSkeleton& mixamoSkeleton() {
  static const SynthesisSkeleton skeleton = [] {
    auto file = readBvh(familyFile("mixamo.bvh"));
    REQUIRE(file.ok());
    auto layout = makeSynthesisLayout(file->motion.skeleton, inferJointRoles(file->motion.skeleton),
                                      "mixamo.bvh");
    REQUIRE(layout.ok());
    return SynthesisSkeleton{file->motion.skeleton, *layout};
  }();
  return skeleton;
}

/// A demo take of `seconds` on the Mixamo skeleton at `fps`.
inline Motion mixamoTake(double seconds, std::uint64_t seed, double fps) {
  DemoTakeOptions options;
  options.seconds = seconds;
  options.seed = seed;
  const Motion demo = resampleMotion(generateDemoMotion(options), fps);
  auto mapping =
      mapSkeletons(mixamoSkeleton(), demo.skeleton, inferJointRoles(demo.skeleton), "demo");
  REQUIRE(mapping.ok());
  return retargetMotion(demo, mixamoSkeleton(), *mapping);
}

/// Channels of `motion` that are not finger rotations (by its inferred roles).
inline std::vector<bool> bodyChannels(const Skeleton& skeleton) {
  std::vector<bool> body(skeleton.channelCount, true);
  for (int joint : inferJointRoles(skeleton).fingerJoints())
    for (std::size_t r = 0; r < skeleton.sampling[std::size_t(joint)].rotationCount; ++r)
      body[std::size_t(skeleton.sampling[std::size_t(joint)].rotationIndex[r])] = false;
  return body;
}

/// How many values differ between two motions of one skeleton, body and finger channels.
inline std::pair<std::size_t, std::size_t> changedChannels(const Motion& a, const Motion& b) {
  const std::vector<bool> body = bodyChannels(a.skeleton);
  std::size_t bodyChanged = 0, fingerChanged = 0;
  for (std::size_t f = 0; f < a.frameCount; ++f)
    for (std::size_t c = 0; c < body.size(); ++c)
      if (a.frame(f)[c] != b.frame(f)[c]) ++(body[c] ? bodyChanged : fingerChanged);
  return {bodyChanged, fingerChanged};
}

} // namespace twh::test
