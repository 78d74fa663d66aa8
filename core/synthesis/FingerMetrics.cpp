#include "core/synthesis/FingerMetrics.h"

#include "core/motion/ForwardKinematics.h"
#include "core/motion/Rotation.h"
#include "core/synthesis/SynthesisLayout.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace twh {

Result<double> fingerAngleErrorDegrees(const Motion& synthesized, const Motion& captured) {
  if (synthesized.frameCount != captured.frameCount || captured.frameCount == 0)
    return Error{"", 0,
                 "finger error: the takes have " + std::to_string(synthesized.frameCount) +
                     " and " + std::to_string(captured.frameCount) + " frames"};
  auto a = findSkeletonJoints(synthesized.skeleton, "synthesized");
  if (!a) return a.error();
  auto b = findSkeletonJoints(captured.skeleton, "captured");
  if (!b) return b.error();
  double sum = 0.0;
  for (std::size_t f = 0; f < captured.frameCount; ++f)
    for (std::size_t i = 0; i < kFingerJointCount; ++i) {
      const double d = std::abs(glm::dot(jointRotation(synthesized, f, a->fingers[i]),
                                         jointRotation(captured, f, b->fingers[i])));
      sum += glm::degrees(2.0 * std::acos(std::min(1.0, d)));
    }
  return sum / double(captured.frameCount * kFingerJointCount);
}

} // namespace twh
