#include "core/synthesis/FingerWriter.h"

#include "core/motion/Rotation.h"
#include "core/synthesis/SynthesisLayout.h"

#include <cmath>

namespace twh {

Result<Motion> writeFingerRotations(const Motion& take, std::span<const int> joints,
                                    std::span<const glm::dquat> rotations, std::size_t frames) {
  const std::size_t count = joints.size();
  if (frames == 0 || rotations.size() != frames * count)
    return Error{"", 0,
                 "finger rotations: expected " + std::to_string(frames) + " x " +
                     std::to_string(count) + " rotations, got " + std::to_string(rotations.size())};
  for (int joint : joints)
    if (take.skeleton.sampling[std::size_t(joint)].rotationCount != 3)
      return Error{"", 0,
                   "finger joint '" + take.skeleton.names[std::size_t(joint)] +
                       "' must have three rotation channels"};
  Motion out = take;
  const double fps = take.fps();
  for (std::size_t f = 0; f < take.frameCount; ++f) {
    const double position = double(f) / fps * kModelFps;
    std::size_t k = std::size_t(std::floor(position + 1e-9));
    double t = position - double(k);
    if (t < 1e-9) t = 0.0;
    if (k + 1 >= frames) k = frames - 1, t = 0.0;
    auto row = out.frame(f);
    for (std::size_t i = 0; i < count; ++i) {
      const JointSampling& s = take.skeleton.sampling[std::size_t(joints[i])];
      const glm::dquat a = rotations[k * count + i];
      const glm::dquat q =
          t == 0.0 ? a : glm::slerp(a, alignHemisphere(rotations[(k + 1) * count + i], a), t);
      const std::array<double, 3> angles = quatToEuler(q, {s.rotationAxis.data(), 3});
      for (std::size_t r = 0; r < 3; ++r) {
        const auto channel = std::size_t(s.rotationIndex[r]);
        const double reference = f > 0 ? out.frame(f - 1)[channel] : take.frame(0)[channel];
        row[channel] = unwrapDegrees(angles[r], reference);
      }
    }
  }
  return out;
}

} // namespace twh
