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

TakeFrames framesFromPoses(const SynthesisLayout& layout, std::span<const std::int32_t> parents,
                           std::size_t frames, const PoseAtFrame& pose,
                           const FeatureTrack* audio10) {
  const std::size_t upperCount = layout.upperBodyCount(), fingerCount = layout.fingerJointCount();
  const std::size_t inputDim = layout.inputDim();
  TakeFrames out;
  out.frames = frames;
  out.inputDim = inputDim;
  out.fingerJoints = fingerCount;
  out.layoutFingerprint = layout.fingerprint();
  out.inputs.assign(frames * inputDim, 0.0f);
  out.fingerQuats.assign(frames * fingerCount * 4, 0.0f);

  std::vector<Transform> locals(parents.size()), worlds(parents.size());
  std::vector<glm::dquat> body(upperCount), fingers(fingerCount);
  std::array<glm::dquat, 2> wrists{};
  for (std::size_t f = 0; f < frames; ++f) {
    pose(f, locals);
    ForwardKinematics{parents, locals, worlds}.run();
    float* row = out.inputs.data() + f * inputDim;
    for (std::size_t i = 0; i < upperCount; ++i) {
      const glm::dquat q =
          continuous(locals[std::size_t(layout.upperBody[i])].rotation, f ? &body[i] : nullptr);
      putQuat(row + 4 * i, q);
      if (f > 0) {
        const glm::dquat d = q - body[i];
        putQuat(row + 4 * (upperCount + i), d);
      }
      body[i] = q;
    }
    const Transform headInverse = worlds[std::size_t(layout.head)].inverse();
    for (std::size_t side = 0; side < 2; ++side) {
      const Transform rel = headInverse * worlds[std::size_t(layout.wrists[side])];
      float* dst = row + upperCount * 8 + 7 * side;
      dst[0] = float(rel.translation.x);
      dst[1] = float(rel.translation.y);
      dst[2] = float(rel.translation.z);
      wrists[side] = continuous(rel.rotation, f ? &wrists[side] : nullptr);
      putQuat(dst + 3, wrists[side]);
    }
    if (audio10 && f < audio10->size()) {
      row[inputDim - 2] = audio10->loudnessSma3[f];
      row[inputDim - 1] = audio10->alphaRatioSma3[f];
    }
    float* fingerRow = out.fingerQuats.data() + f * fingerCount * 4;
    for (std::size_t i = 0; i < fingerCount; ++i) {
      fingers[i] =
          continuous(locals[std::size_t(layout.fingers[i])].rotation, f ? &fingers[i] : nullptr);
      putQuat(fingerRow + 4 * i, fingers[i]);
    }
  }
  return out;
}

TakeFrames extractTakeFrames(const Motion& motion, const SynthesisLayout& layout,
                             const FeatureTrack* audio10) {
  const Motion slow = resampleMotion(motion, kModelFps);
  TakeFrames out = framesFromPoses(
      layout, motion.skeleton.parents, slow.frameCount,
      [&](std::size_t f, std::span<Transform> locals) { sampleLocalPose(slow, f, locals); },
      audio10);
  out.hasFingers = detectFingers(motion, layout.roles).hasFingers();
  return out;
}

Result<TakeFrames> loadTakeFrames(const std::filesystem::path& bvh,
                                  const std::optional<std::filesystem::path>& wav) {
  auto file = readBvh(bvh);
  if (!file) return file.error();
  auto layout = loadSynthesisLayout(file->motion.skeleton, bvh.string());
  if (!layout) return layout.error();
  std::optional<FeatureTrack> audio10;
  if (wav) {
    auto track = extractFeatures(*wav);
    if (!track) return track.error();
    audio10 = resampleTrack(*track, int(kModelFps));
  }
  return extractTakeFrames(file->motion, *layout, audio10 ? &*audio10 : nullptr);
}

} // namespace twh
