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

DistalAxisEstimator::DistalAxisEstimator(const SynthesisLayout& layout)
    : fingerJoints_(layout.fingerJointCount()) {
  for (const auto& hand : layout.distal)
    joints_.insert(joints_.end(), hand.begin(), hand.end());
  scatter_.assign(joints_.size(), {});
  sum_.assign(joints_.size(), glm::dvec3(0.0));
}

void DistalAxisEstimator::add(const TakeFrames& take) {
  for (std::size_t f = 0; f < take.frames; ++f) {
    const float* row = take.fingerQuats.data() + f * fingerJoints_ * 4;
    for (std::size_t slot = 0; slot < joints_.size(); ++slot) {
      const glm::dvec3 v = rotationVector(quatAt(row + 4 * joints_[slot]));
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          scatter_[slot][std::size_t(3 * r + c)] += v[r] * v[c];
      sum_[slot] += v;
    }
  }
}

DistalAxes DistalAxisEstimator::axes() const {
  DistalAxes out(joints_.size());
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

std::vector<float> encodeOutputs(const TakeFrames& take, const SynthesisLayout& layout,
                                 const DistalAxes& axes) {
  const std::size_t outputDim = layout.outputDim(), values = layout.fingerValueDim();
  const std::size_t fingerJoints = layout.fingerJointCount();
  std::vector<float> out(take.frames * outputDim, 0.0f);
  for (std::size_t f = 0; f < take.frames; ++f) {
    const float* q = take.fingerQuats.data() + f * fingerJoints * 4;
    float* row = out.data() + f * outputDim;
    std::size_t axis = 0;
    for (std::size_t hand = 0; hand < 2; ++hand) {
      float* dst = row + layout.handOffset(hand);
      const std::vector<std::size_t>& proximal = layout.proximal[hand];
      for (std::size_t k = 0; k < proximal.size(); ++k)
        for (std::size_t c = 0; c < 4; ++c)
          dst[4 * k + c] = q[4 * proximal[k] + c];
      const std::vector<std::size_t>& distal = layout.distal[hand];
      for (std::size_t k = 0; k < distal.size(); ++k)
        dst[4 * proximal.size() + k] = float(twistAngle(quatAt(q + 4 * distal[k]), axes[axis++]));
    }
    if (f > 0)
      for (std::size_t i = 0; i < values; ++i)
        row[values + i] = row[i] - row[i - outputDim];
  }
  return out;
}

std::vector<glm::dquat> decodeFingerRotations(std::span<const float> outputs, std::size_t stride,
                                              std::size_t frames, const SynthesisLayout& layout,
                                              const DistalAxes& axes) {
  const std::size_t fingerJoints = layout.fingerJointCount();
  std::vector<glm::dquat> out(frames * fingerJoints, glm::dquat(1, 0, 0, 0));
  for (std::size_t f = 0; f < frames; ++f) {
    const float* row = outputs.data() + f * stride;
    glm::dquat* dst = out.data() + f * fingerJoints;
    std::size_t axis = 0;
    for (std::size_t hand = 0; hand < 2; ++hand) {
      const float* src = row + layout.handOffset(hand);
      const std::vector<std::size_t>& proximal = layout.proximal[hand];
      for (std::size_t k = 0; k < proximal.size(); ++k) {
        glm::dquat q = quatAt(src + 4 * k);
        const double n = glm::length(q);
        dst[proximal[k]] = n > 1e-8 ? q / n : glm::dquat(1, 0, 0, 0);
      }
      const std::vector<std::size_t>& distal = layout.distal[hand];
      for (std::size_t k = 0; k < distal.size(); ++k)
        dst[distal[k]] = glm::angleAxis(double(src[4 * proximal.size() + k]), axes[axis++]);
    }
  }
  return out;
}

} // namespace twh
