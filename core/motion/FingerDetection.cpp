#include "core/motion/FingerDetection.h"

#include <algorithm>

namespace twh {

FingerStatus detectFingers(const Motion& motion, const SkeletonRoles& roles) {
  FingerStatus status;
  const std::vector<int> joints = roles.fingerJoints();
  status.jointCount = joints.size();
  if (!status.present() || motion.frameCount == 0) return status;
  std::vector<std::int32_t> columns;
  for (int j : joints) {
    const JointSampling& s = motion.skeleton.sampling[std::size_t(j)];
    for (std::uint8_t r = 0; r < s.rotationCount; ++r)
      columns.push_back(s.rotationIndex[r]);
  }
  std::vector<double> low(columns.size()), high(columns.size());
  const auto first = motion.frame(0);
  for (std::size_t c = 0; c < columns.size(); ++c)
    low[c] = high[c] = first[std::size_t(columns[c])];
  for (std::size_t f = 1; f < motion.frameCount; ++f) {
    const auto row = motion.frame(f);
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const double v = row[std::size_t(columns[c])];
      low[c] = std::min(low[c], v);
      high[c] = std::max(high[c], v);
    }
  }
  for (std::size_t c = 0; c < columns.size(); ++c)
    status.rangeDegrees = std::max(status.rangeDegrees, high[c] - low[c]);
  return status;
}

FingerStatus detectFingers(const Motion& motion) {
  return detectFingers(motion, inferJointRoles(motion.skeleton));
}

} // namespace twh
