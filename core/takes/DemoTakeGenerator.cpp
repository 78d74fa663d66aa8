#include "core/takes/DemoTakeGenerator.h"

#include "core/io/AtomicFile.h"
#include "core/motion/BvhReader.h"
#include "core/motion/BvhWriter.h"
#include "core/takes/TwhHierarchy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace twh {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegrees = 180.0 / kPi;
constexpr double kFps = 90.0;
constexpr double kLegLength = 77.2; // hip to ankle in the TWH hierarchy, cm
constexpr int kWristLagFrames = 6;
constexpr double kMaxSeconds = 4.0 * 3600.0;

// Random streams of one take seed (DemoRandom's `stream`); planSpeech and
// synthesizeSpeech use 1 and 2.
enum Stream : std::uint64_t { kGestureStream = 3, kRhythmStream = 4, kNoiseStreams = 100 };

std::uint64_t takeSeed(const DemoTakeOptions& options) {
  return DemoRandom(options.seed, 1000 + std::uint64_t(options.takeNumber)).next();
}

double clampedSeconds(double seconds) {
  return std::clamp(seconds, 1.0 / kFps, kMaxSeconds);
}

/// A smooth random curve: Catmull-Rom through N(0, sigma) knots every `spacing` seconds.
class SmoothNoise {
public:
  SmoothNoise(std::uint64_t seed, std::uint64_t stream, double seconds, double spacing,
              double sigma)
      : spacing_(spacing), knots_(std::size_t(seconds / spacing) + 4) {
    DemoRandom random(seed, kNoiseStreams + stream);
    for (double& knot : knots_)
      knot = sigma * random.normal();
  }

  /// t in [0, seconds].
  double at(double t) const {
    const double x = t / spacing_;
    const std::size_t i = std::size_t(x);
    const double u = x - double(i);
    const double p0 = knots_[i], p1 = knots_[i + 1], p2 = knots_[i + 2], p3 = knots_[i + 3];
    return 0.5 * (2.0 * p1 + (p2 - p0) * u + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u * u +
                  (3.0 * (p1 - p2) + p3 - p0) * u * u * u);
  }

private:
  double spacing_;
  std::vector<double> knots_;
};

/// Where one joint's channels sit in a frame, by axis X, Y, Z.
struct JointSlots {
  std::array<std::int32_t, 3> position{};
  std::array<std::int32_t, 3> rotation{};
};

JointSlots slotsOf(const Skeleton& skeleton, const std::string& name) {
  const int joint = skeleton.find(name);
  if (joint < 0) throw std::logic_error("the embedded TWH hierarchy has no joint " + name);
  const JointSampling& sampling = skeleton.sampling[std::size_t(joint)];
  JointSlots slots{sampling.position, {-1, -1, -1}};
  for (std::uint8_t k = 0; k < sampling.rotationCount; ++k)
    slots.rotation[sampling.rotationAxis[k]] = sampling.rotationIndex[k];
  for (int a = 0; a < 3; ++a)
    if (slots.position[a] < 0 || slots.rotation[a] < 0)
      throw std::logic_error("the embedded TWH hierarchy lacks a channel of " + name);
  return slots;
}

/// The joints one side drives; index 0 is the right side, 1 the left.
struct SideSlots {
  JointSlots shoulder, scap, arm, armTwist, forearm, wristTwist, wrist, upleg, foot;
  std::array<JointSlots, 4> knuckle, middle, tip; // index, middle, ring, pinky
  std::array<JointSlots, 4> thumb;                // thumb0..3
};

struct RigSlots {
  JointSlots world, root, neck, head, jaw;
  std::array<JointSlots, 4> spine;
  std::array<SideSlots, 2> sides;
};

RigSlots rigSlots(const Skeleton& skeleton) {
  RigSlots rig;
  rig.world = slotsOf(skeleton, "body_world");
  rig.root = slotsOf(skeleton, "b_root");
  rig.neck = slotsOf(skeleton, "b_neck0");
  rig.head = slotsOf(skeleton, "b_head");
  rig.jaw = slotsOf(skeleton, "b_jaw");
  for (int k = 0; k < 4; ++k)
    rig.spine[k] = slotsOf(skeleton, "b_spine" + std::to_string(k));
  static constexpr const char* kFingers[] = {"index", "middle", "ring", "pinky"};
  for (int s = 0; s < 2; ++s) {
    const std::string p = s == 0 ? "b_r_" : "b_l_";
    SideSlots& side = rig.sides[std::size_t(s)];
    side.shoulder = slotsOf(skeleton, p + "shoulder");
    side.scap = slotsOf(skeleton, (s == 0 ? "p_r_" : "p_l_") + std::string("scap"));
    side.arm = slotsOf(skeleton, p + "arm");
    side.armTwist = slotsOf(skeleton, p + "arm_twist");
    side.forearm = slotsOf(skeleton, p + "forearm");
    side.wristTwist = slotsOf(skeleton, p + "wrist_twist");
    side.wrist = slotsOf(skeleton, p + "wrist");
    side.upleg = slotsOf(skeleton, p + "upleg");
    side.foot = slotsOf(skeleton, p + "foot");
    for (std::size_t k = 0; k < 4; ++k) {
      side.knuckle[k] = slotsOf(skeleton, p + kFingers[k] + "1");
      side.middle[k] = slotsOf(skeleton, p + kFingers[k] + "2");
      side.tip[k] = slotsOf(skeleton, p + kFingers[k] + "3");
      side.thumb[k] = slotsOf(skeleton, p + "thumb" + std::to_string(k));
    }
  }
  return rig;
}

/// The real TWH hierarchy, parsed once. It is part of the build, so a failure here is a
/// defect of the build, not of any input.
const Skeleton& twhSkeleton() {
  static const Skeleton skeleton = [] {
    auto parsed = parseBvhHierarchy(twhHierarchyText(), "twh-skeleton-hierarchy.bvh");
    if (!parsed)
      throw std::logic_error("the embedded TWH hierarchy does not parse: " + parsed.error().text());
    return std::move(parsed).value();
  }();
  return skeleton;
}

double raisedCosine(double x) {
  return 0.5 - 0.5 * std::cos(kPi * std::clamp(x, 0.0, 1.0));
}

/// A beat around a vowel onset (tau = 0): the hand rises from 0.35 s before, peaks 80 ms
/// before, and the stroke comes down to rest 60 ms after.
double beatShape(double tau) {
  if (tau <= -0.35 || tau >= 0.06) return 0.0;
  if (tau < -0.08) return raisedCosine((tau + 0.35) / 0.27);
  return 1.0 - raisedCosine((tau + 0.08) / 0.14);
}

/// Per frame: how far each arm is lifted into gesture space (hold), its beats, and the
/// head's nods.
struct GestureTracks {
  std::array<std::vector<double>, 2> hold, beat;
  std::vector<double> nod;
};

GestureTracks planGestures(const SpeechPlan& plan, std::size_t frames, std::uint64_t seed) {
  DemoRandom random(seed, kGestureStream);
  GestureTracks tracks;
  for (int s = 0; s < 2; ++s) {
    tracks.hold[std::size_t(s)].assign(frames, 0.0);
    tracks.beat[std::size_t(s)].assign(frames, 0.0);
  }
  tracks.nod.assign(frames, 0.0);
  const auto frameRange = [&](double from, double to) {
    const auto first = std::size_t(std::clamp(std::floor(from * kFps), 0.0, double(frames)));
    const auto last = std::size_t(std::clamp(std::ceil(to * kFps), 0.0, double(frames)));
    return std::pair{first, last};
  };
  for (const Phrase& phrase : plan.phrases) {
    const double pick = random.uniform();
    const std::array<bool, 2> uses{pick < 0.75, pick >= 0.5}; // right only, both, left only
    const double lift = random.uniform(0.7, 1.0);
    const auto [first, last] = frameRange(phrase.start - 0.45, phrase.end + 0.45);
    for (std::size_t f = first; f < last; ++f) {
      const double t = double(f) / kFps;
      const double level = lift * raisedCosine(std::min((t - phrase.start + 0.45) / 0.35,
                                                        (phrase.end + 0.45 - t) / 0.4));
      for (std::size_t s = 0; s < 2; ++s)
        if (uses[s]) tracks.hold[s][f] = std::max(tracks.hold[s][f], level);
    }
    for (std::size_t i = 0; i < phrase.syllableCount; ++i) {
      const Syllable& syllable = plan.syllables[phrase.firstSyllable + i];
      const double amplitude =
          syllable.stressed ? random.uniform(0.7, 1.0) : random.uniform(0.1, 0.3);
      const auto [from, to] = frameRange(syllable.vowelStart - 0.35, syllable.vowelStart + 0.06);
      for (std::size_t f = from; f < to; ++f) {
        const double shape = beatShape(double(f) / kFps - syllable.vowelStart);
        for (std::size_t s = 0; s < 2; ++s)
          if (uses[s]) tracks.beat[s][f] = std::max(tracks.beat[s][f], amplitude * shape);
        if (syllable.stressed) tracks.nod[f] = std::max(tracks.nod[f], shape);
      }
    }
  }
  return tracks;
}

/// Slow random curves of the body, each its own stream.
struct BodyNoise {
  SmoothNoise shiftX, shiftZ, rootYaw, twist, neck, headPitch, headYaw, headRoll;
  BodyNoise(std::uint64_t seed, double seconds)
      : shiftX(seed, 0, seconds, 2.0, 0.4), shiftZ(seed, 1, seconds, 3.0, 0.6),
        rootYaw(seed, 2, seconds, 2.5, 1.5), twist(seed, 3, seconds, 2.0, 1.5),
        neck(seed, 4, seconds, 1.5, 0.8), headPitch(seed, 5, seconds, 0.9, 1.5),
        headYaw(seed, 6, seconds, 1.6, 4.0), headRoll(seed, 7, seconds, 1.4, 1.5) {}
};

struct SideNoise {
  SmoothNoise armZ, armY, twist, elbow, pronation, wristFlex, wristDeviation, thumbCurl, opposition;
  std::array<SmoothNoise, 4> fingers;
  SideNoise(std::uint64_t seed, std::uint64_t base, double seconds)
      : armZ(seed, base + 0, seconds, 1.1, 2.0), armY(seed, base + 1, seconds, 1.1, 2.0),
        twist(seed, base + 2, seconds, 1.3, 3.0), elbow(seed, base + 3, seconds, 0.9, 2.5),
        pronation(seed, base + 4, seconds, 1.2, 4.0), wristFlex(seed, base + 5, seconds, 0.8, 3.0),
        wristDeviation(seed, base + 6, seconds, 0.8, 3.0),
        thumbCurl(seed, base + 7, seconds, 0.3, 1.5), opposition(seed, base + 8, seconds, 0.3, 1.5),
        fingers{SmoothNoise(seed, base + 9, seconds, 0.3, 1.5),
                SmoothNoise(seed, base + 10, seconds, 0.3, 1.5),
                SmoothNoise(seed, base + 11, seconds, 0.3, 1.5),
                SmoothNoise(seed, base + 12, seconds, 0.3, 1.5)} {}
};

/// The noise of one hand's fingers at one frame, in degrees (all 0 in a noFingers take).
struct FingerNoise {
  std::array<double, 4> curl{};
  double thumbCurl = 0.0;
  double opposition = 0.0;
};

FingerNoise fingerNoiseAt(const SideNoise& noise, double t) {
  FingerNoise out;
  for (std::size_t k = 0; k < 4; ++k)
    out.curl[k] = noise.fingers[k].at(t);
  out.thumbCurl = noise.thumbCurl.at(t);
  out.opposition = noise.opposition.at(t);
  return out;
}

/// Writes the finger channels of one hand from the rule (the comment of DemoTakeGenerator.h).
void poseFingers(std::span<double> row, const SideSlots& side, double mirror,
                 const DemoFingerRule& rule, const FingerDrivers& drivers,
                 const FingerNoise& noise) {
  const double base = fingerCurlBase(rule, drivers);
  for (std::size_t k = 0; k < 4; ++k) {
    const double curl = std::clamp(kFingerCurlGain[k] * base + noise.curl[k], -5.0, 85.0);
    row[std::size_t(side.knuckle[k].rotation[2])] = mirror * curl;
    row[std::size_t(side.knuckle[k].rotation[1])] =
        mirror * kFingerSpread[k] * (6.0 + 5.0 * drivers.energy - 0.06 * curl);
    row[std::size_t(side.middle[k].rotation[2])] = mirror * std::clamp(1.15 * curl, 0.0, 100.0);
    row[std::size_t(side.tip[k].rotation[2])] = mirror * std::clamp(0.75 * curl, 0.0, 80.0);
  }
  row[std::size_t(side.thumb[0].rotation[0])] =
      10.0 + 12.0 * drivers.flex + 8.0 * drivers.energy + noise.opposition;
  const double thumbCurl = 0.55 * base + noise.thumbCurl;
  row[std::size_t(side.thumb[1].rotation[2])] = mirror * 0.4 * thumbCurl;
  row[std::size_t(side.thumb[2].rotation[2])] = mirror * 0.8 * thumbCurl;
  row[std::size_t(side.thumb[3].rotation[2])] = mirror * 0.7 * thumbCurl;
}

Motion animate(const SpeechPlan& plan, const Audio& voice, bool fingers, std::uint64_t seed) {
  Motion motion;
  motion.skeleton = twhSkeleton();
  motion.frameTime = 1.0 / kFps;
  motion.frameCount =
      std::max<std::size_t>(1, std::size_t(std::llround(plan.durationSeconds * kFps)));
  const Skeleton& skeleton = motion.skeleton;
  const std::size_t channels = skeleton.channelCount;
  const RigSlots rig = rigSlots(skeleton);

  std::vector<double> rest(channels, 0.0);
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j)
    for (int a = 0; a < 3; ++a)
      if (skeleton.sampling[j].position[a] >= 0)
        rest[std::size_t(skeleton.sampling[j].position[a])] = skeleton.offsets[j][a];
  // Rows are appended, not zero-filled first: a 10-minute take is 215 MB of values.
  motion.values.reserve(motion.frameCount * channels);

  const double seconds = plan.durationSeconds;
  const GestureTracks gestures = planGestures(plan, motion.frameCount, seed);
  const std::vector<double> energy =
      voiceEnergyEnvelope(voice, motion.frameCount, motion.frameTime);
  const BodyNoise body(seed, seconds);
  const std::array<SideNoise, 2> sideNoise{SideNoise(seed, 20, seconds),
                                           SideNoise(seed, 40, seconds)};
  DemoRandom rhythm(seed, kRhythmStream);
  const double breathPeriod = rhythm.uniform(3.6, 4.8),
               breathPhase = rhythm.uniform(0.0, 2.0 * kPi);
  const double shiftPeriod = rhythm.uniform(12.0, 20.0),
               shiftPhase = rhythm.uniform(0.0, 2.0 * kPi);

  for (std::size_t f = 0; f < motion.frameCount; ++f) {
    motion.values.insert(motion.values.end(), rest.begin(), rest.end());
    const std::span<double> row = motion.frame(f);
    const auto set = [&](std::int32_t slot, double value) { row[std::size_t(slot)] = value; };
    const double t = double(f) / kFps;
    const double breath = std::sin(2.0 * kPi * t / breathPeriod + breathPhase);
    const double speaking = std::max(gestures.hold[0][f], gestures.hold[1][f]);

    // Weight shift: the root moves over the feet, the pelvis tilts, the legs compensate.
    const double shiftX =
        1.8 * std::sin(2.0 * kPi * t / shiftPeriod + shiftPhase) + body.shiftX.at(t);
    const double shiftZ = body.shiftZ.at(t);
    const double tilt = 0.4 * shiftX, yaw = body.rootYaw.at(t);
    set(rig.world.position[0], shiftX);
    set(rig.world.position[2], shiftZ);
    set(rig.root.rotation[2], tilt);
    set(rig.root.rotation[1], yaw);
    const double legSideways = std::asin(shiftX / kLegLength) * kDegrees;
    const double legForward = std::asin(shiftZ / kLegLength) * kDegrees;
    for (const SideSlots& side : rig.sides) {
      set(side.upleg.rotation[2], -tilt - legSideways);
      set(side.upleg.rotation[0], legForward);
      set(side.upleg.rotation[1], -yaw);
      set(side.foot.rotation[2], legSideways);
      set(side.foot.rotation[0], -legForward);
    }

    for (std::size_t k = 0; k < 4; ++k)
      set(rig.spine[k].rotation[0], 0.3 * breath + (k == 2 ? 1.2 * speaking : 0.0));
    set(rig.spine[1].rotation[1],
        body.twist.at(t) - 3.0 * (gestures.hold[0][f] - gestures.hold[1][f]));
    set(rig.neck.rotation[0], body.neck.at(t));
    set(rig.head.rotation[0], 2.5 * gestures.nod[f] + body.headPitch.at(t));
    set(rig.head.rotation[1], body.headYaw.at(t));
    set(rig.head.rotation[2], body.headRoll.at(t));
    set(rig.jaw.rotation[0], 1.0 + 10.0 * energy[f]);

    for (std::size_t s = 0; s < 2; ++s) {
      const SideSlots& side = rig.sides[s];
      const SideNoise& noise = sideNoise[s];
      const double mirror = s == 0 ? 1.0 : -1.0;
      const double hold = gestures.hold[s][f], beat = gestures.beat[s][f];
      const double lagged = f >= kWristLagFrames ? gestures.beat[s][f - kWristLagFrames] : 0.0;
      const double raise = 6.0 + 20.0 * hold + 10.0 * beat + noise.armY.at(t);
      const double elbow = 14.0 + 40.0 * hold + 22.0 * beat + noise.elbow.at(t);
      set(side.shoulder.rotation[2], -mirror * (0.4 * breath + 2.5 * beat));
      set(side.scap.rotation[2], -mirror * 1.5 * hold);
      set(side.arm.rotation[2], mirror * (83.0 - 12.0 * hold - 6.0 * beat + noise.armZ.at(t)));
      set(side.arm.rotation[1], mirror * raise);
      set(side.armTwist.rotation[0], noise.twist.at(t));
      set(side.forearm.rotation[1], mirror * elbow);
      set(side.wristTwist.rotation[0], -25.0 * hold + noise.pronation.at(t));
      set(side.wrist.rotation[2],
          mirror * (6.0 + 6.0 * hold + 18.0 * (lagged - beat) + noise.wristFlex.at(t)));
      set(side.wrist.rotation[1], mirror * (5.0 * beat + noise.wristDeviation.at(t)));

      const DemoFingerRule& rule = s == 0 ? kRightFingerRule : kLeftFingerRule;
      if (!fingers) {
        poseFingers(row, side, mirror, rule, FingerDrivers{}, FingerNoise{});
        continue;
      }
      double speed = 0.0;
      if (f > 0) {
        const std::span<const double> previous = motion.frame(f - 1);
        for (std::int32_t slot : side.wrist.rotation) {
          const double d = row[std::size_t(slot)] - previous[std::size_t(slot)];
          speed += d * d;
        }
        speed = std::sqrt(speed) * kFps;
      }
      const FingerDrivers drivers{elbow / 90.0, raise / 45.0, speed / 100.0, energy[f]};
      poseFingers(row, side, mirror, rule, drivers, fingerNoiseAt(noise, t));
    }
  }
  return motion;
}

} // namespace

double fingerCurlBase(const DemoFingerRule& rule, const FingerDrivers& d) {
  return rule.rest + rule.flex * d.flex + rule.raise * d.raise + rule.wristSpeed * d.wristSpeed +
         rule.energy * d.energy;
}

std::vector<double> voiceEnergyEnvelope(const Audio& audio, std::size_t frameCount,
                                        double frameTime) {
  std::vector<double> envelope(frameCount, 0.0);
  const double rate = audio.sampleRate;
  const auto clampSample = [&](double t) {
    return std::size_t(std::clamp(std::round(t * rate), 0.0, double(audio.samples.size())));
  };
  const double smoothing = 1.0 - std::exp(-frameTime / 0.08);
  double smoothed = 0.0;
  for (std::size_t f = 0; f < frameCount; ++f) {
    const double t = double(f) * frameTime;
    const std::size_t first = clampSample(t - 0.025), last = clampSample(t + 0.025);
    double sum = 0.0;
    for (std::size_t i = first; i < last; ++i)
      sum += double(audio.samples[i]) * audio.samples[i];
    const double rms = last > first ? std::sqrt(sum / double(last - first)) : 0.0;
    const double level = std::clamp((20.0 * std::log10(rms + 1e-10) + 50.0) / 40.0, 0.0, 1.0);
    smoothed += smoothing * (level - smoothed);
    envelope[f] = smoothed;
  }
  return envelope;
}

DemoTake generateDemoTake(const DemoTakeOptions& options) {
  const std::uint64_t seed = takeSeed(options);
  DemoTake take;
  take.plan = planSpeech(clampedSeconds(options.seconds), seed);
  take.voice = synthesizeSpeech(take.plan, options.sampleRate, seed);
  take.motion = animate(take.plan, take.voice, options.fingers, seed);
  return take;
}

Motion generateDemoMotion(const DemoTakeOptions& options) {
  return generateDemoTake(options).motion;
}

Audio generateDemoVoice(const DemoTakeOptions& options) {
  const std::uint64_t seed = takeSeed(options);
  return synthesizeSpeech(planSpeech(clampedSeconds(options.seconds), seed), options.sampleRate,
                          seed);
}

DemoTakePaths demoTakePaths(const std::filesystem::path& dir, int takeNumber, bool fingers) {
  const std::string take = "take" + std::to_string(takeNumber);
  const std::string participant = "deep" + std::to_string(takeNumber + 100);
  return {
      dir / (take + (fingers ? "_hasFingers_" : "_noFingers_") + participant + "_scale_local.bvh"),
      dir / (take + "_" + participant + ".wav")};
}

Result<Done> writeWav16(const std::filesystem::path& path, const Audio& audio) {
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  std::string bytes;
  const auto put = [&](std::uint32_t value, int size) {
    for (int k = 0; k < size; ++k)
      bytes += char((value >> (8 * k)) & 0xFFu);
  };
  const auto dataBytes = std::uint32_t(2 * audio.samples.size());
  const auto rate = std::uint32_t(audio.sampleRate);
  bytes += "RIFF";
  put(36 + dataBytes, 4);
  bytes += "WAVEfmt ";
  put(16, 4);
  put(1, 2); // PCM
  put(1, 2); // mono
  put(rate, 4);
  put(2 * rate, 4);
  put(2, 2);
  put(16, 2);
  bytes += "data";
  put(dataBytes, 4);
  constexpr std::size_t kBlock = 1 << 16;
  for (std::size_t i = 0; i < audio.samples.size(); ++i) {
    const auto value =
        std::int16_t(std::lround(std::clamp(double(audio.samples[i]), -1.0, 1.0) * 32767.0));
    put(std::uint16_t(value), 2);
    if (bytes.size() >= kBlock) {
      file->write(bytes);
      bytes.clear();
    }
  }
  file->write(bytes);
  return file->commit();
}

Result<DemoTakePaths> writeDemoTake(const std::filesystem::path& dir,
                                    const DemoTakeOptions& options) {
  const DemoTake take = generateDemoTake(options);
  const DemoTakePaths paths = demoTakePaths(dir, options.takeNumber, options.fingers);
  if (auto written = writeBvhFile(paths.bvh, take.motion, BvhWriteOptions{6}); !written)
    return written.error();
  if (auto written = writeWav16(paths.wav, take.voice); !written) return written.error();
  return paths;
}

} // namespace twh
