#include "core/synthesis/TakeFrames.h"

#include "core/features/ExtractFeatures.h"
#include "core/motion/BvhReader.h"
#include "core/motion/FingerDetection.h"
#include "core/motion/ForwardKinematics.h"
#include "core/motion/Resample.h"
#include "core/motion/Rotation.h"

namespace twh {

namespace {

void putQuat(float* out, const glm::dquat& q) {
  out[0] = float(q.w);
  out[1] = float(q.x);
  out[2] = float(q.y);
  out[3] = float(q.z);
}

/// Makes q sign-continuous with the previous frame's value (frame 0: w >= 0).
glm::dquat continuous(const glm::dquat& q, const glm::dquat* previous) {
  if (previous) return alignHemisphere(q, *previous);
  return q.w < 0 ? -q : q;
}

} // namespace

Result<TakeFrames> extractTakeFrames(const Motion& motion, const FeatureTrack* audio10,
                                     const std::string& file) {
  auto found = findSkeletonJoints(motion.skeleton, file);
  if (!found) return found.error();
  const SkeletonJoints& joints = *found;
  const Motion slow = resampleMotion(motion, kModelFps);
  TakeFrames out;
  out.frames = slow.frameCount;
  out.hasFingers = detectFingers(motion).hasFingers();
  out.inputs.assign(out.frames * kInputDim, 0.0f);
  out.fingerQuats.assign(out.frames * kFingerJointCount * 4, 0.0f);

  const std::size_t jointCount = motion.skeleton.jointCount();
  std::vector<Transform> locals(jointCount), worlds(jointCount);
  std::array<glm::dquat, kUpperBodyCount> body{};
  std::array<glm::dquat, kFingerJointCount> fingers{};
  std::array<glm::dquat, 2> wrists{};
  for (std::size_t f = 0; f < out.frames; ++f) {
    sampleLocalPose(slow, f, locals);
    ForwardKinematics{motion.skeleton.parents, locals, worlds}.run();
    float* row = out.inputs.data() + f * kInputDim;
    for (std::size_t i = 0; i < kUpperBodyCount; ++i) {
      const glm::dquat q =
          continuous(locals[std::size_t(joints.upperBody[i])].rotation, f ? &body[i] : nullptr);
      putQuat(row + 4 * i, q);
      if (f > 0) {
        const glm::dquat d = q - body[i];
        putQuat(row + 4 * (kUpperBodyCount + i), d);
      }
      body[i] = q;
    }
    const Transform headInverse = worlds[std::size_t(joints.head)].inverse();
    const int wristJoints[2] = {joints.leftWrist, joints.rightWrist};
    for (std::size_t side = 0; side < 2; ++side) {
      const Transform rel = headInverse * worlds[std::size_t(wristJoints[side])];
      float* dst = row + kUpperBodyCount * 8 + 7 * side;
      dst[0] = float(rel.translation.x);
      dst[1] = float(rel.translation.y);
      dst[2] = float(rel.translation.z);
      wrists[side] = continuous(rel.rotation, f ? &wrists[side] : nullptr);
      putQuat(dst + 3, wrists[side]);
    }
    if (audio10 && f < audio10->size()) {
      row[kInputDim - 2] = audio10->loudnessSma3[f];
      row[kInputDim - 1] = audio10->alphaRatioSma3[f];
    }
    float* fingerRow = out.fingerQuats.data() + f * kFingerJointCount * 4;
    for (std::size_t i = 0; i < kFingerJointCount; ++i) {
      fingers[i] =
          continuous(locals[std::size_t(joints.fingers[i])].rotation, f ? &fingers[i] : nullptr);
      putQuat(fingerRow + 4 * i, fingers[i]);
    }
  }
  return out;
}

Result<TakeFrames> loadTakeFrames(const std::filesystem::path& bvh,
                                  const std::optional<std::filesystem::path>& wav) {
  auto file = readBvh(bvh);
  if (!file) return file.error();
  std::optional<FeatureTrack> audio10;
  if (wav) {
    auto track = extractFeatures(*wav);
    if (!track) return track.error();
    audio10 = resampleTrack(*track, int(kModelFps));
  }
  return extractTakeFrames(file->motion, audio10 ? &*audio10 : nullptr, bvh.string());
}

} // namespace twh
