#include "core/audio/Audio.h"
#include "core/motion/BvhReader.h"
#include "core/motion/FingerDetection.h"
#include "core/motion/ForwardKinematics.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/support/TempDir.h"
#include "tests/support/TextFiles.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

using namespace twh;
using twh::test::TempDir;

namespace {

/// Frame index of a joint's rotation channel about `axis` (0 X, 1 Y, 2 Z).
std::size_t rotationSlot(const Skeleton& skeleton, const std::string& joint, int axis) {
  const int j = skeleton.find(joint);
  REQUIRE(j >= 0);
  const JointSampling& s = skeleton.sampling[std::size_t(j)];
  for (std::uint8_t k = 0; k < s.rotationCount; ++k)
    if (s.rotationAxis[k] == axis) return std::size_t(s.rotationIndex[k]);
  FAIL("no rotation channel");
  return 0;
}

std::vector<double> channel(const Motion& motion, std::size_t slot) {
  std::vector<double> out(motion.frameCount);
  for (std::size_t f = 0; f < motion.frameCount; ++f)
    out[f] = motion.frame(f)[slot];
  return out;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = double(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return sab / std::sqrt(saa * sbb);
}

double rmsDbfs(const Audio& audio, double from, double to) {
  const auto first = std::size_t(from * audio.sampleRate),
             last = std::size_t(to * audio.sampleRate);
  double sum = 0;
  for (std::size_t i = first; i < last; ++i)
    sum += double(audio.samples[i]) * audio.samples[i];
  return 20.0 * std::log10(std::sqrt(sum / double(last - first)) + 1e-12);
}

bool inMask(const SpeechPlan& plan, double from, double to) {
  return plan.hasMask() && to > plan.maskStart - 0.1 && from < plan.maskEnd + 0.1;
}

/// The finger rule's knuckle curl of the middle finger (gain 1), predicted from drivers
/// measured on the written files alone.
std::vector<double> predictedCurl(const Motion& motion, const Audio& voice, char side,
                                  const DemoFingerRule& rule) {
  const Skeleton& sk = motion.skeleton;
  const std::string p = std::string("b_") + side + "_";
  const double mirror = side == 'r' ? 1.0 : -1.0;
  const std::size_t elbow = rotationSlot(sk, p + "forearm", 1),
                    raise = rotationSlot(sk, p + "arm", 1);
  const std::size_t wrist[3] = {rotationSlot(sk, p + "wrist", 0), rotationSlot(sk, p + "wrist", 1),
                                rotationSlot(sk, p + "wrist", 2)};
  const std::vector<double> energy =
      voiceEnergyEnvelope(voice, motion.frameCount, motion.frameTime);
  std::vector<double> out(motion.frameCount);
  for (std::size_t f = 0; f < motion.frameCount; ++f) {
    double speed = 0;
    for (std::size_t slot : wrist)
      if (f > 0) speed += std::pow(motion.frame(f)[slot] - motion.frame(f - 1)[slot], 2);
    FingerDrivers d;
    d.flex = mirror * motion.frame(f)[elbow] / 90.0;
    d.raise = mirror * motion.frame(f)[raise] / 45.0;
    d.wristSpeed = std::sqrt(speed) * 90.0 / 100.0;
    d.energy = energy[f];
    out[f] = fingerCurlBase(rule, d);
  }
  return out;
}

} // namespace

TEST_CASE("the same seed writes the same bytes, another seed other bytes") {
  TempDir a("same-a"), b("same-b"), c("other");
  DemoTakeOptions options;
  options.seconds = 25;
  options.seed = 7;
  const auto first = writeDemoTake(a.path(), options);
  const auto second = writeDemoTake(b.path(), options);
  options.seed = 8;
  const auto other = writeDemoTake(c.path(), options);
  REQUIRE(first.ok());
  REQUIRE(second.ok());
  REQUIRE(other.ok());
  CHECK(test::readText(first->bvh) == test::readText(second->bvh));
  CHECK(test::readText(first->wav) == test::readText(second->wav));
  CHECK(test::readText(first->bvh) != test::readText(other->bvh));
  CHECK(test::readText(first->wav) != test::readText(other->wav));
  // Nothing but the two files: the temporary files were renamed.
  CHECK(std::distance(std::filesystem::directory_iterator(a.path()),
                      std::filesystem::directory_iterator()) == 2);

  options.seed = 7;
  options.takeNumber = 2;
  const DemoTake take2 = generateDemoTake(options);
  options.takeNumber = 1;
  const DemoTake take1 = generateDemoTake(options);
  CHECK(take1.motion.values != take2.motion.values);
  CHECK(take1.voice.samples != take2.voice.samples);
}

TEST_CASE("demo files follow the TWH naming scheme") {
  const DemoTakePaths with = demoTakePaths("dir", 3, true);
  const DemoTakePaths without = demoTakePaths("dir", 3, false);
  CHECK(with.bvh == std::filesystem::path("dir/take3_hasFingers_deep103_scale_local.bvh"));
  CHECK(with.wav == std::filesystem::path("dir/take3_deep103.wav"));
  CHECK(without.bvh == std::filesystem::path("dir/take3_noFingers_deep103_scale_local.bvh"));
  CHECK(without.wav == with.wav);
}

TEST_CASE("a written demo take has the TWH shape") {
  TempDir dir("shape");
  for (int rate : {16000, 48000}) {
    DemoTakeOptions options;
    options.seconds = 12;
    options.sampleRate = rate;
    const auto paths = writeDemoTake(dir.path(), options);
    REQUIRE(paths.ok());
    auto bvh = readBvh(paths->bvh);
    REQUIRE(bvh.ok());
    const Motion& motion = bvh->motion;
    CHECK(bvh->warnings.empty());
    CHECK(motion.skeleton.jointCount() == 83);
    CHECK(motion.skeleton.channelCount == 498);
    CHECK(motion.frameCount == 12 * 90);
    CHECK(motion.fps() == Approx(90.0).epsilon(1e-6));
    CHECK(std::all_of(motion.values.begin(), motion.values.end(),
                      [](double v) { return std::isfinite(v); }));
    // Six decimals, like the real files: the first value of the first row.
    const std::string text = test::readText(paths->bvh);
    const std::size_t row = text.find('\n', text.find("Frame Time:")) + 1;
    const std::string value = text.substr(row, text.find(' ', row) - row);
    CHECK(value.size() - value.find('.') - 1 == 6);

    auto audio = readAudio(paths->wav);
    REQUIRE(audio.ok());
    CHECK(audio->sampleRate == rate);
    CHECK(audio->sourceChannels == 1);
    CHECK(audio->samples.size() == std::size_t(12 * rate));
    CHECK(std::all_of(audio->samples.begin(), audio->samples.end(),
                      [](float v) { return std::isfinite(v); }));
  }
}

TEST_CASE("position channels hold the OFFSETs except the root's weight shift") {
  DemoTakeOptions options;
  options.seconds = 20;
  const Motion motion = generateDemoMotion(options);
  const Skeleton& sk = motion.skeleton;
  const int world = sk.find("body_world");
  double shift = 0;
  for (std::size_t j = 0; j < sk.jointCount(); ++j)
    for (int a = 0; a < 3; ++a) {
      const std::size_t slot = std::size_t(sk.sampling[j].position[a]);
      for (std::size_t f = 0; f < motion.frameCount; f += 7) {
        if (int(j) == world)
          shift = std::max(shift, std::abs(motion.frame(f)[slot]));
        else
          REQUIRE(motion.frame(f)[slot] == sk.offsets[j][a]);
      }
    }
  CHECK(shift > 0.5);
  CHECK(shift < 5.0);
}

TEST_CASE("fingers move in a hasFingers take and stay fixed in a noFingers take") {
  DemoTakeOptions options;
  options.seconds = 30;
  const Motion moving = generateDemoMotion(options);
  options.fingers = false;
  const Motion fixed = generateDemoMotion(options);
  CHECK(detectFingers(moving).hasFingers());
  CHECK_FALSE(detectFingers(fixed).hasFingers());
  CHECK(detectFingers(fixed).present());

  for (int j : inferJointRoles(moving.skeleton).fingerJoints()) {
    const JointSampling& s = fixed.skeleton.sampling[std::size_t(j)];
    for (std::uint8_t k = 0; k < s.rotationCount; ++k) {
      const std::vector<double> values = channel(fixed, std::size_t(s.rotationIndex[k]));
      CHECK(
          std::all_of(values.begin(), values.end(), [&](double v) { return v == values.front(); }));
    }
  }
  for (const char* name : {"b_r_index1", "b_r_middle2", "b_r_pinky3", "b_l_ring1", "b_l_middle2",
                           "b_l_index3", "b_r_thumb2", "b_l_thumb3"}) {
    INFO(name);
    const auto values = channel(moving, rotationSlot(moving.skeleton, name, 2));
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    CHECK(*high - *low > 8.0);
  }
  // Everything but the fingers is the same motion.
  const std::size_t wrist = rotationSlot(moving.skeleton, "b_l_wrist", 2);
  CHECK(channel(moving, wrist) == channel(fixed, wrist));
}

TEST_CASE("finger curl follows the documented rule from arm motion and voice energy") {
  TempDir dir("rule");
  DemoTakeOptions options;
  options.seconds = 60;
  options.seed = 3;
  const auto paths = writeDemoTake(dir.path(), options);
  REQUIRE(paths.ok());
  auto bvh = readBvh(paths->bvh);
  auto voice = readAudio(paths->wav);
  REQUIRE(bvh.ok());
  REQUIRE(voice.ok());
  const Motion& motion = bvh->motion;

  for (char side : {'r', 'l'}) {
    INFO("side " << side);
    const DemoFingerRule& own = side == 'r' ? kRightFingerRule : kLeftFingerRule;
    const DemoFingerRule& other = side == 'r' ? kLeftFingerRule : kRightFingerRule;
    std::vector<double> curl =
        channel(motion, rotationSlot(motion.skeleton, std::string("b_") + side + "_middle1", 2));
    if (side == 'l')
      for (double& v : curl)
        v = -v;
    const std::vector<double> predicted = predictedCurl(motion, *voice, side, own);
    const std::vector<double> wrongHand = predictedCurl(motion, *voice, side, other);
    double residual = 0, wrongResidual = 0;
    for (std::size_t f = 0; f < curl.size(); ++f) {
      residual += std::pow(curl[f] - predicted[f], 2) / double(curl.size());
      wrongResidual += std::pow(curl[f] - wrongHand[f], 2) / double(curl.size());
    }
    // What is left is the documented noise (knots of 1.5 deg).
    CHECK(std::sqrt(residual) < 2.0);
    CHECK(std::sqrt(residual) > 0.3);
    CHECK(correlation(curl, predicted) > 0.9);
    CHECK(std::sqrt(wrongResidual) > 2.0 * std::sqrt(residual));
  }
}

TEST_CASE("curling the fingers bends them toward the palm; arms hang at rest") {
  DemoTakeOptions options;
  options.seconds = 30;
  Motion motion = generateDemoMotion(options);
  const Skeleton& sk = motion.skeleton;
  const std::size_t f = 0;
  for (char side : {'r', 'l'}) {
    INFO("side " << side);
    const std::string p = std::string("b_") + side + "_";
    const double mirror = side == 'r' ? 1.0 : -1.0;
    const int wrist = sk.find(p + "wrist"), shoulder = sk.find(p + "arm"),
              elbow = sk.find(p + "forearm");
    const int tip = sk.find(p + "middle3");
    auto tipInHand = [&](double curl) {
      for (const char* joint : {"middle1", "middle2", "middle3"})
        motion.frame(f)[rotationSlot(sk, p + joint, 2)] = mirror * curl;
      const auto pose = worldPose(motion, f);
      return pose[std::size_t(wrist)].inverse().apply(pose[std::size_t(tip)].translation);
    };
    const glm::dvec3 straight = tipInHand(0), curled = tipInHand(40);
    // The palm faces -Y in the hand's frame (the thumbs sit on that side).
    CHECK(curled.y < straight.y - 2.0);
    const auto pose = worldPose(motion, f);
    CHECK(pose[std::size_t(elbow)].translation.y <
          pose[std::size_t(shoulder)].translation.y - 20.0);
    CHECK(pose[std::size_t(wrist)].translation.y < pose[std::size_t(elbow)].translation.y);
  }
  // Over the whole take the hands stay below the shoulders and in front of the back.
  const int rightShoulder = sk.find("b_r_arm");
  for (std::size_t frame = 0; frame < motion.frameCount; frame += 9) {
    const auto pose = worldPose(motion, frame);
    for (const char* name : {"b_r_middle3", "b_l_middle3", "b_r_thumb3", "b_l_thumb3"}) {
      const glm::dvec3 p = pose[std::size_t(sk.find(name))].translation;
      REQUIRE(p.y < pose[std::size_t(rightShoulder)].translation.y);
      REQUIRE(p.z > -15.0);
    }
  }
}

TEST_CASE("arms beat during phrases and rest in pauses") {
  DemoTakeOptions options;
  options.seconds = 90;
  const DemoTake take = generateDemoTake(options);
  const Motion& motion = take.motion;
  const std::size_t right = rotationSlot(motion.skeleton, "b_r_forearm", 1);
  const std::size_t left = rotationSlot(motion.skeleton, "b_l_forearm", 1);
  const auto flexAt = [&](double t) {
    const auto row =
        motion.frame(std::min(motion.frameCount - 1, std::size_t(std::lround(t * 90.0))));
    return std::max(row[right], -row[left]);
  };
  int pauses = 0, beats = 0;
  double beatFlex = 0;
  for (std::size_t p = 0; p + 1 < take.plan.phrases.size(); ++p) {
    const double from = take.plan.phrases[p].end, to = take.plan.phrases[p + 1].start;
    if (to - from < 1.0) continue;
    ++pauses;
    CHECK(flexAt(0.5 * (from + to)) < 25.0);
  }
  for (const Syllable& s : take.plan.syllables)
    if (s.stressed) ++beats, beatFlex += flexAt(s.vowelStart - 0.08);
  REQUIRE(pauses > 3);
  REQUIRE(beats > 10);
  CHECK(beatFlex / beats > 45.0);
}

TEST_CASE("the voice is speech-like: loud vowels, quiet pauses, one exact-zero mask") {
  DemoTakeOptions options;
  options.seconds = 60;
  options.seed = 11;
  const DemoTake take = generateDemoTake(options);
  const SpeechPlan& plan = take.plan;
  const Audio& voice = take.voice;
  REQUIRE(plan.hasMask());
  CHECK(plan.maskEnd - plan.maskStart == Approx(1.0));

  int vowels = 0, pauses = 0;
  for (const Syllable& s : plan.syllables) {
    if (!s.stressed || inMask(plan, s.start, s.end)) continue;
    ++vowels;
    const double middle = 0.5 * (s.vowelStart + s.end);
    CHECK(rmsDbfs(voice, middle - 0.02, middle + 0.02) > -30.0);

    // The pitch of the vowel: the shortest lag between 70 and 300 Hz whose autocorrelation
    // comes within 10% of the highest (so that a multiple of the period does not win).
    const auto centre = std::size_t(middle * voice.sampleRate);
    std::vector<double> scores;
    const int minLag = voice.sampleRate / 300, maxLag = voice.sampleRate / 70;
    for (int lag = minLag; lag <= maxLag; ++lag) {
      double sum = 0;
      for (std::size_t i = centre - 400; i < centre + 400; ++i)
        sum += double(voice.samples[i]) * voice.samples[i + std::size_t(lag)];
      scores.push_back(sum);
    }
    const double highest = *std::max_element(scores.begin(), scores.end());
    const auto first =
        std::find_if(scores.begin(), scores.end(), [&](double v) { return v >= 0.9 * highest; });
    const int bestLag = minLag + int(first - scores.begin());
    const double f0 = double(voice.sampleRate) / bestLag;
    CHECK(f0 > 0.7 * plan.basePitchHz);
    CHECK(f0 < 1.5 * plan.basePitchHz);
  }
  for (std::size_t p = 0; p + 1 < plan.phrases.size(); ++p) {
    const double from = plan.phrases[p].end + 0.1, to = plan.phrases[p + 1].start - 0.05;
    if (to - from < 0.2 || inMask(plan, from, to)) continue;
    ++pauses;
    const double level = rmsDbfs(voice, from, to);
    CHECK(level < -55.0);
    CHECK(level > -80.0); // a noise floor, not digital silence
  }
  CHECK(vowels > 10);
  CHECK(pauses > 5);

  // The longest run of exact zeros is the masked passage.
  std::size_t run = 0, longest = 0, longestEnd = 0;
  for (std::size_t i = 0; i < voice.samples.size(); ++i) {
    run = voice.samples[i] == 0.0f ? run + 1 : 0;
    if (run > longest) longest = run, longestEnd = i + 1;
  }
  const std::size_t masked = std::size_t(std::lround(plan.maskEnd * voice.sampleRate)) -
                             std::size_t(std::lround(plan.maskStart * voice.sampleRate));
  CHECK(longest >= masked);
  CHECK(longest <= masked + 2); // the floor noise may touch zero beside the mask
  CHECK(longestEnd == std::size_t(std::lround(plan.maskEnd * voice.sampleRate)));

  options.seconds = 12;
  CHECK_FALSE(generateDemoTake(options).plan.hasMask());
}
