#include "core/synthesis/FingerMetrics.h"

#include "core/motion/ForwardKinematics.h"
#include "core/motion/Rotation.h"
#include "core/synthesis/FingerChains.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <span>

namespace twh {

namespace {

/// Sum over `fingers` of the angle between the two takes' local rotations at frame f.
double frameAngleSumDegrees(const Motion& synthesized, const Motion& captured, std::size_t f,
                            std::span<const int> fingers) {
  double sum = 0.0;
  for (int joint : fingers) {
    // The angle of the relative rotation, from atan2 (exactly 0 for equal rotations).
    const glm::dquat r =
        glm::conjugate(jointRotation(synthesized, f, joint)) * jointRotation(captured, f, joint);
    sum += glm::degrees(2.0 * std::atan2(glm::length(glm::dvec3(r.x, r.y, r.z)), std::abs(r.w)));
  }
  return sum;
}

/// Sum over frames and `fingers` of the angle between the two takes' local rotations.
Result<double> angleSumDegrees(const Motion& synthesized, const Motion& captured,
                               std::span<const int> fingers) {
  if (synthesized.frameCount != captured.frameCount || captured.frameCount == 0)
    return Error{"", 0,
                 "finger error: the takes have " + std::to_string(synthesized.frameCount) +
                     " and " + std::to_string(captured.frameCount) + " frames"};
  if (synthesized.skeleton.names != captured.skeleton.names)
    return Error{"", 0, "finger error: the takes have different skeletons"};
  if (fingers.empty()) return Error{"", 0, "finger error: the skeleton has no finger joints"};
  double sum = 0.0;
  for (std::size_t f = 0; f < captured.frameCount; ++f)
    sum += frameAngleSumDegrees(synthesized, captured, f, fingers);
  return sum;
}

/// Sum over fingertips and frames t + 3 < frames of |p[t+3] - 3p[t+2] + 3p[t+1] - p[t]|
/// (cm; the caller scales by fps^3).
double thirdDifferenceSum(std::span<const glm::dvec3> tips, std::size_t frames) {
  const std::size_t count = tips.size() / frames;
  double sum = 0.0;
  for (std::size_t f = 0; f + 3 < frames; ++f)
    for (std::size_t k = 0; k < count; ++k) {
      const auto at = [&](std::size_t d) { return tips[(f + d) * count + k]; };
      sum += glm::length(at(3) - 3.0 * at(2) + 3.0 * at(1) - at(0));
    }
  return sum;
}

void addSpeeds(std::span<const glm::dvec3> tips, std::size_t frames, double fps,
               SpeedHistogram& histogram) {
  const std::size_t count = tips.size() / frames;
  for (std::size_t f = 0; f + 1 < frames; ++f)
    for (std::size_t k = 0; k < count; ++k) {
      const double speed = glm::length(tips[(f + 1) * count + k] - tips[f * count + k]) * fps;
      histogram[std::min(kSpeedBins - 1, std::size_t(speed / kSpeedBinWidth))] += 1.0;
    }
}

} // namespace

Result<double> fingerAngleErrorDegrees(const Motion& synthesized, const Motion& captured) {
  const std::vector<int> fingers = inferJointRoles(captured.skeleton).fingerJoints();
  auto sum = angleSumDegrees(synthesized, captured, fingers);
  if (!sum) return sum.error();
  return *sum / double(captured.frameCount * fingers.size());
}

Result<std::vector<double>> fingerErrorPerSecond(const Motion& synthesized, const Motion& captured,
                                                 std::optional<std::size_t> hand) {
  const SkeletonRoles roles = inferJointRoles(captured.skeleton);
  std::vector<int> fingers;
  if (!hand)
    fingers = roles.fingerJoints();
  else
    for (const auto& chain : roles.fingers.at(*hand))
      fingers.insert(fingers.end(), chain.begin(), chain.end());
  if (auto whole = angleSumDegrees(synthesized, captured, fingers); !whole) return whole.error();
  const auto perSecond = std::size_t(std::lround(captured.fps()));
  std::vector<double> out;
  for (std::size_t f = 0; perSecond > 0 && f + perSecond <= captured.frameCount; f += perSecond) {
    double sum = 0.0;
    for (std::size_t i = f; i < f + perSecond; ++i)
      sum += frameAngleSumDegrees(synthesized, captured, i, fingers);
    out.push_back(sum / double(perSecond * fingers.size()));
  }
  return out;
}

double hellingerDistance(const SpeedHistogram& a, const SpeedHistogram& b) {
  double sa = 0.0, sb = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < kSpeedBins; ++i)
    sa += a[i], sb += b[i];
  if (sa <= 0.0 || sb <= 0.0) return 1.0;
  // 1 - sum sqrt(p q) = sum (sqrt p - sqrt q)^2 / 2 for distributions; this form is exact
  // at 0.
  for (std::size_t i = 0; i < kSpeedBins; ++i) {
    const double d = std::sqrt(a[i] / sa) - std::sqrt(b[i] / sb);
    squares += d * d;
  }
  return std::min(1.0, std::sqrt(squares / 2.0));
}

Result<Done> FingerScoreAccumulator::add(const Motion& synthesized, const Motion& captured,
                                         const SynthesisLayout& layout, const std::string& file) {
  auto angles = angleSumDegrees(synthesized, captured, layout.fingers);
  if (!angles) return Error{file, 0, angles.error().message};
  auto tips = fingertipTrack(synthesized, layout, file);
  if (!tips) return tips.error();
  auto capturedTips = fingertipTrack(captured, layout, file);
  if (!capturedTips) return capturedTips.error();
  const std::size_t frames = captured.frameCount;
  const double fps = captured.fps();
  angleSum_ += *angles / double(layout.fingerJointCount());
  for (std::size_t i = 0; i < tips->size(); ++i)
    tipSum_ += glm::length((*tips)[i] - (*capturedTips)[i]) / double(layout.fingertipCount());
  frames_ += frames;
  const double jerkScale = fps * fps * fps / 100.0; // cm per frame^3 -> m/s^3
  jerkSum_ += thirdDifferenceSum(*tips, frames) * jerkScale;
  capturedJerkSum_ += thirdDifferenceSum(*capturedTips, frames) * jerkScale;
  jerkCount_ += frames > 3 ? (frames - 3) * layout.fingertipCount() : 0;
  addSpeeds(*tips, frames, fps, synthesizedSpeeds_);
  addSpeeds(*capturedTips, frames, fps, capturedSpeeds_);
  return Done{};
}

FingerScores FingerScoreAccumulator::scores() const {
  FingerScores out;
  out.frames = frames_;
  if (frames_ == 0) return out;
  out.angleErrorDegrees = angleSum_ / double(frames_);
  out.tipErrorCm = tipSum_ / double(frames_);
  if (jerkCount_ > 0) {
    out.jerk = jerkSum_ / double(jerkCount_);
    out.capturedJerk = capturedJerkSum_ / double(jerkCount_);
  }
  out.hellinger = hellingerDistance(synthesizedSpeeds_, capturedSpeeds_);
  return out;
}

} // namespace twh
