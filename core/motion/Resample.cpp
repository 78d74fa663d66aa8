#include "core/motion/Resample.h"

#include "core/motion/Rotation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace twh {

namespace {

/// Source position of a target time, snapped onto a source frame when within rounding.
void sourcePosition(double time, double frameTime, std::size_t lastFrame, std::size_t& index,
                    double& fraction) {
  const double position = time / frameTime;
  const double nearest = std::round(position);
  if (std::abs(position - nearest) < 1e-6) {
    index = std::size_t(nearest);
    fraction = 0.0;
  } else {
    index = std::size_t(std::floor(position));
    fraction = position - double(index);
  }
  if (index >= lastFrame) {
    index = lastFrame;
    fraction = 0.0;
  }
}

void blendFrame(const Skeleton& skeleton, const double* a, const double* b, double t, double* out) {
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const JointSampling& s = skeleton.sampling[j];
    for (int axis = 0; axis < 3; ++axis) {
      const std::int32_t i = s.position[axis];
      if (i >= 0) out[i] = a[i] + (b[i] - a[i]) * t;
    }
    if (s.rotationCount == 0) continue;
    std::array<double, 3> angleA{}, angleB{};
    for (std::uint8_t r = 0; r < s.rotationCount; ++r) {
      angleA[r] = a[s.rotationIndex[r]];
      angleB[r] = b[s.rotationIndex[r]];
    }
    const std::span<const std::uint8_t> axes(s.rotationAxis.data(), s.rotationCount);
    const glm::dquat qa = eulerToQuat({angleA.data(), s.rotationCount}, axes);
    const glm::dquat qb = alignHemisphere(eulerToQuat({angleB.data(), s.rotationCount}, axes), qa);
    const std::array<double, 3> angles = quatToEuler(glm::slerp(qa, qb, t), axes);
    for (std::uint8_t r = 0; r < s.rotationCount; ++r)
      out[s.rotationIndex[r]] = unwrapDegrees(angles[r], angleA[r]);
  }
}

} // namespace

Motion resampleMotion(const Motion& motion, double targetFps) {
  Motion out;
  out.skeleton = motion.skeleton;
  out.frameTime = 1.0 / targetFps;
  if (motion.frameCount == 0) return out;
  const std::size_t channels = motion.skeleton.channelCount;
  const std::size_t lastFrame = motion.frameCount - 1;
  out.frameCount = std::size_t(std::floor(motion.frameTimeAt(lastFrame) * targetFps + 1e-6)) + 1;
  out.values.resize(out.frameCount * channels);
  for (std::size_t k = 0; k < out.frameCount; ++k)
    sampleMotionAt(motion, double(k) / targetFps, {out.values.data() + k * channels, channels});
  return out;
}

void sampleMotionAt(const Motion& motion, double seconds, std::span<double> out) {
  if (motion.frameCount == 0) return;
  const std::size_t channels = motion.skeleton.channelCount;
  std::size_t index;
  double fraction;
  sourcePosition(std::max(seconds, 0.0), 1.0 / motion.fps(), motion.frameCount - 1, index,
                 fraction);
  const double* a = motion.values.data() + index * channels;
  if (fraction == 0.0)
    std::copy(a, a + channels, out.data());
  else
    blendFrame(motion.skeleton, a, a + channels, fraction, out.data());
}

} // namespace twh
