#pragma once

#include "core/Error.h"
#include "core/motion/Motion.h"
#include "core/synthesis/SynthesisLayout.h"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace twh {

/// Mean joint-angle error in degrees between the fingers of two versions of one take: the
/// angle of the relative rotation between their local rotations, averaged over every frame
/// and the finger joints (by their inferred roles). Refuses takes whose frame counts or
/// skeletons differ and skeletons without finger joints.
Result<double> fingerAngleErrorDegrees(const Motion& synthesized, const Motion& captured);

/// The same per whole second of the takes (round(fps) frames from the first; a last
/// partial second is left out), over the fingers of one hand (kLeft / kRight) or of both
/// when `hand` is nullopt. Refuses what fingerAngleErrorDegrees refuses, and a hand
/// without finger joints.
Result<std::vector<double>> fingerErrorPerSecond(const Motion& synthesized, const Motion& captured,
                                                 std::optional<std::size_t> hand = {});

/// Fingertip speed histograms (cm/s, fingertips in the wrist frame, at the take's rate):
/// kSpeedBins bins kSpeedBinWidth wide from 0, the last one also counting every faster speed.
inline constexpr double kSpeedBinWidth = 2.0;
inline constexpr std::size_t kSpeedBins = 50;
using SpeedHistogram = std::array<double, kSpeedBins>;

/// Hellinger distance sqrt(1 - sum sqrt(p_i q_i)) between two histograms normalised to sum
/// 1: 0 for the same shape, 1 for disjoint ones (and when either is empty).
double hellingerDistance(const SpeedHistogram& a, const SpeedHistogram& b);

/// The figures of `twh eval` for one method against the capture, over all its takes.
struct FingerScores {
  double angleErrorDegrees = 0.0; ///< geodesic angle, mean over frames and finger joints
  double tipErrorCm = 0.0;        ///< fingertip distance in the wrist frame, mean over frames, tips
  double jerk = 0.0;              ///< mean |third difference| * fps^3 of fingertips, m/s^3
  double capturedJerk = 0.0;      ///< the same of the captured fingers
  double hellinger = 0.0;         ///< between synthesized and captured speed histograms
  std::size_t frames = 0;         ///< take frames compared
};

/// Accumulates FingerScores over takes, each frame of each take weighing the same; the
/// histograms are pooled over all takes before the Hellinger distance. Fingertips come
/// from each take's own local pose (fingertipTrack); jerk and speed use its frame rate.
class FingerScoreAccumulator {
public:
  /// Adds one take: the synthesized and captured versions, `layout` built from its
  /// skeleton. Refuses what fingerAngleErrorDegrees and fingertipTrack refuse (`file` names
  /// the take).
  Result<Done> add(const Motion& synthesized, const Motion& captured, const SynthesisLayout& layout,
                   const std::string& file);
  /// The figures over every take added so far (all zero before the first).
  FingerScores scores() const;

private:
  double angleSum_ = 0.0, tipSum_ = 0.0, jerkSum_ = 0.0, capturedJerkSum_ = 0.0;
  std::size_t frames_ = 0, jerkCount_ = 0;
  SpeedHistogram synthesizedSpeeds_{}, capturedSpeeds_{};
};

} // namespace twh
