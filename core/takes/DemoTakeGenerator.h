#pragma once

#include "core/Error.h"
#include "core/audio/Audio.h"
#include "core/motion/Motion.h"
#include "core/takes/SpeechSynthesizer.h"

#include <cstdint>
#include <filesystem>
#include <vector>

// Synthetic takes shaped like the Talking With Hands data, for the demo, the benchmarks and
// the finger-synthesis models, which must have something real to learn and be measured on.
//
// Motion: the real 83-joint TWH hierarchy (6 channels a joint, ZXY, cm), 90 fps. Every
// position channel equals its joint's OFFSET, except the root body_world, whose X and Z
// carry a slow weight shift (legs counter-rotate so the feet stay put). With all rotations
// zero the skeleton stands in the hierarchy's rest pose (arms along -X / +X, palms down,
// facing +Z); angles below are for the right side, the left side mirrors them (Y and Z
// rotations negated, X kept). Idle sway: breathing in b_spine0..3, weight shift, small
// head and torso motion. Speech gestures: in each phrase one or both arms rise into gesture
// space (b_*_arm, b_*_forearm, b_*_wrist_twist) and beat on the syllables: a beat's stroke
// ends at the vowel onset (stressed syllables beat fully, others faintly), the wrist
// follows through 6 frames late, the head nods on stressed syllables; the arms rest in
// pauses. The jaw opens with the voice energy.
//
// Fingers (DemoFingerRule): per hand and frame, with the drivers
//   f = elbow flexion / 90 deg (b_*_forearm Yrotation, mirrored on the left),
//   r = forward arm raise / 45 deg (b_*_arm Yrotation, mirrored),
//   w = wrist angular speed / 100 deg/s (90 * |change of b_*_wrist's three rotation
//       channels since the previous frame|, 0 on frame 0),
//   e = voiceEnergyEnvelope of the take's written WAV (0 in silence, about 1 in loud vowels),
// the knuckle curl of finger k (index, middle, ring, pinky) is
//   curl_k = clamp(gain_k * (rest + flex*f + raise*r + wristSpeed*w + energy*e) + n_k, -5, 85)
// with n_k smooth noise (Catmull-Rom through N(0, 1.5 deg) knots every 0.3 s). The knuckle
// (*1) curls about its Z axis (toward the palm), the middle joint (*2) by 1.15 * curl_k and
// the tip (*3) by 0.75 * curl_k about the same axis (clamped to [0, 100] and [0, 80]). The
// knuckles spread about Y by spread_k * (6 + 5e - 0.06 curl_k) deg. The thumb opposes about
// thumb0's X by 10 + 12f + 8e deg plus noise, and curls by c = 0.55 * base + noise (base =
// the bracket above) spread over thumb1..3 about Z as 0.4c, 0.8c, 0.7c. The two hands use
// different coefficients (kRightFingerRule, kLeftFingerRule). A take without fingers keeps
// every finger channel at the pose of f = r = w = e = 0 and no noise.

namespace twh {

/// What to generate. seconds is clamped to (1/90 s, 4 h]; the take number is mixed into the
/// seed, so the takes of one seed differ from each other.
struct DemoTakeOptions {
  double seconds = 60.0;
  std::uint64_t seed = 1;
  int takeNumber = 1;     ///< N of take{N}_...; also names the participant, deep{N + 100}
  int sampleRate = 16000; ///< of the voice; the CLI offers 16000 and 48000
  bool fingers = true;    ///< false: a noFingers take, fingers in one fixed pose
};

/// Coefficients of the finger rule of one hand, in degrees (see the comment at the top).
struct DemoFingerRule {
  double rest;
  double flex;
  double raise;
  double wristSpeed;
  double energy;
};
inline constexpr DemoFingerRule kRightFingerRule{16.0, 28.0, -10.0, -8.0, 14.0};
inline constexpr DemoFingerRule kLeftFingerRule{22.0, 10.0, -4.0, 9.0, 24.0};
/// Per finger, in the order index, middle, ring, pinky.
inline constexpr double kFingerCurlGain[4] = {0.75, 1.0, 1.15, 1.3};
inline constexpr double kFingerSpread[4] = {1.0, 0.15, -0.55, -1.1};

/// The normalised drivers of the finger rule for one hand and frame.
struct FingerDrivers {
  double flex = 0.0;
  double raise = 0.0;
  double wristSpeed = 0.0;
  double energy = 0.0;
};

/// The noise-free bracket of the rule: rest + flex*f + raise*r + wristSpeed*w + energy*e.
double fingerCurlBase(const DemoFingerRule& rule, const FingerDrivers& drivers);

/// The voice energy driver per motion frame: the RMS of the samples within 25 ms of the
/// frame's time, as (dBFS + 50) / 40 clamped to [0, 1], smoothed by a causal one-pole
/// filter with an 80 ms time constant. Frames past the end of the audio see silence.
std::vector<double> voiceEnergyEnvelope(const Audio& audio, std::size_t frameCount,
                                        double frameTime);

/// A generated take: the plan both tracks follow, the voice and the motion.
struct DemoTake {
  SpeechPlan plan;
  Audio voice;
  Motion motion;
};

/// Generates one take in memory (a 10-minute take in well under a second of motion work).
/// Same options, same values.
DemoTake generateDemoTake(const DemoTakeOptions& options);
/// Only the motion (the voice is still synthesised: the fingers depend on it).
Motion generateDemoMotion(const DemoTakeOptions& options);
/// Only the voice.
Audio generateDemoVoice(const DemoTakeOptions& options);

/// The files of one take, named as the TWH release names them so the take scanner pairs
/// them: DIR/take{N}_{hasFingers|noFingers}_deep{N+100}_scale_local.bvh and
/// DIR/take{N}_deep{N+100}.wav.
struct DemoTakePaths {
  std::filesystem::path bvh;
  std::filesystem::path wav;
};
DemoTakePaths demoTakePaths(const std::filesystem::path& dir, int takeNumber, bool fingers);

/// Writes mono 16-bit PCM WAV atomically (a temporary file renamed on success); samples are
/// clamped to [-1, 1] and scaled by 32767.
Result<Done> writeWav16(const std::filesystem::path& path, const Audio& audio);

/// Generates a take and writes its BVH (6 decimals, like the real files) and WAV atomically
/// into the existing folder `dir`.
Result<DemoTakePaths> writeDemoTake(const std::filesystem::path& dir,
                                    const DemoTakeOptions& options);

} // namespace twh
