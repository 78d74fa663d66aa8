#include "core/synthesis/FingerEncoding.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace twh {

namespace {

glm::dquat quatAt(const float* q) {
  return glm::dquat(q[0], q[1], q[2], q[3]);
}

/// Rotation vector (axis * angle, radians) of a unit quaternion with w >= 0.
glm::dvec3 rotationVector(glm::dquat q) {
  if (q.w < 0) q = -q;
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-12) return glm::dvec3(0.0);
  return v * (2.0 * std::atan2(s, q.w) / s);
}

/// Twist angle (radians, in [-pi, pi]) of q about the unit axis a.
double twistAngle(glm::dquat q, const glm::dvec3& a) {
  if (q.w < 0) q = -q;
  return 2.0 * std::atan2(q.x * a.x + q.y * a.y + q.z * a.z, q.w);
}

} // namespace

void DistalAxisEstimator::add(const TakeFrames& take) {
  for (std::size_t f = 0; f < take.frames; ++f) {
    const float* row = take.fingerQuats.data() + f * kFingerJointCount * 4;
    for (std::size_t hand = 0; hand < 2; ++hand)
      for (std::size_t k = 0; k < kDistalFingers.size(); ++k) {
        const std::size_t slot = hand * kDistalFingers.size() + k;
        const glm::dvec3 v =
            rotationVector(quatAt(row + 4 * (hand * 16 + std::size_t(kDistalFingers[k]))));
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            scatter_[slot][std::size_t(3 * r + c)] += v[r] * v[c];
        sum_[slot] += v;
      }
  }
}

DistalAxes DistalAxisEstimator::axes() const {
  DistalAxes out{};
  for (std::size_t slot = 0; slot < out.size(); ++slot) {
    const auto& m = scatter_[slot];
    // Power iteration from the column with the largest norm.
    glm::dvec3 v(0.0);
    double best = 0.0;
    for (int c = 0; c < 3; ++c) {
      const glm::dvec3 column(m[std::size_t(c)], m[std::size_t(3 + c)], m[std::size_t(6 + c)]);
      if (glm::length(column) > best) best = glm::length(column), v = column;
    }
    if (best < 1e-12) {
      out[slot] = glm::dvec3(0, 0, 1);
      continue;
    }
    v = glm::normalize(v);
    for (int it = 0; it < 200; ++it) {
      const glm::dvec3 next(m[0] * v.x + m[1] * v.y + m[2] * v.z,
                            m[3] * v.x + m[4] * v.y + m[5] * v.z,
                            m[6] * v.x + m[7] * v.y + m[8] * v.z);
      v = glm::normalize(next);
    }
    if (glm::dot(v, sum_[slot]) < 0) v = -v;
    out[slot] = v;
  }
  return out;
}

std::vector<float> encodeOutputs(const TakeFrames& take, const DistalAxes& axes) {
  std::vector<float> out(take.frames * kOutputDim, 0.0f);
  for (std::size_t f = 0; f < take.frames; ++f) {
    const float* q = take.fingerQuats.data() + f * kFingerJointCount * 4;
    float* row = out.data() + f * kOutputDim;
    for (std::size_t hand = 0; hand < 2; ++hand) {
      float* dst = row + hand * kHandValueDim;
      for (std::size_t k = 0; k < kProximalFingers.size(); ++k)
        for (std::size_t c = 0; c < 4; ++c)
          dst[4 * k + c] = q[4 * (hand * 16 + std::size_t(kProximalFingers[k])) + c];
      for (std::size_t k = 0; k < kDistalFingers.size(); ++k) {
        const glm::dquat joint = quatAt(q + 4 * (hand * 16 + std::size_t(kDistalFingers[k])));
        dst[4 * kProximalFingers.size() + k] =
            float(twistAngle(joint, axes[hand * kDistalFingers.size() + k]));
      }
    }
    if (f > 0)
      for (std::size_t i = 0; i < kFingerValueDim; ++i)
        row[kFingerValueDim + i] = row[i] - row[i - kOutputDim];
  }
  return out;
}

std::vector<glm::dquat> decodeFingerRotations(std::span<const float> outputs, std::size_t stride,
                                              std::size_t frames, const DistalAxes& axes) {
  std::vector<glm::dquat> out(frames * kFingerJointCount, glm::dquat(1, 0, 0, 0));
  for (std::size_t f = 0; f < frames; ++f) {
    const float* row = outputs.data() + f * stride;
    glm::dquat* dst = out.data() + f * kFingerJointCount;
    for (std::size_t hand = 0; hand < 2; ++hand) {
      const float* src = row + hand * kHandValueDim;
      for (std::size_t k = 0; k < kProximalFingers.size(); ++k) {
        glm::dquat q = quatAt(src + 4 * k);
        const double n = glm::length(q);
        dst[hand * 16 + std::size_t(kProximalFingers[k])] =
            n > 1e-8 ? q / n : glm::dquat(1, 0, 0, 0);
      }
      for (std::size_t k = 0; k < kDistalFingers.size(); ++k)
        dst[hand * 16 + std::size_t(kDistalFingers[k])] = glm::angleAxis(
            double(src[4 * kProximalFingers.size() + k]), axes[hand * kDistalFingers.size() + k]);
    }
  }
  return out;
}

} // namespace twh
