#include "core/motion/BvhReader.h"
#include "core/motion/FingerDetection.h"
#include "core/motion/JointRoles.h"
#include "tests/app/TwhProcess.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

const fs::path& folder() {
  static const DemoTakesFolder f("ml-cli", "--seconds 12 --takes 3 --seed 3", "takes");
  return f.path();
}

} // namespace

TEST_CASE("twh model --arch gives the parameter count of a preset") {
  const TwhRun run = runTwh("model --arch tcn --preset paper --json");
  REQUIRE(run.status == 0);
  const auto json = nlohmann::json::parse(run.out);
  CHECK(json["parameters"] == 29480136);
  CHECK(json["architecture"] == "tcn");
  CHECK(runTwh("model --arch gru").status == 2);
}

TEST_CASE("twh train, model and synth work end to end on demo takes") {
  const fs::path model = folder() / "lstm.twhm";
  const TwhRun train = runTwh("train --arch lstm --data " + (folder() / "takes").string() +
                              " --out " + model.string() + " --epochs 3 --seed 2 --threads 1");
  INFO(train.err);
  REQUIRE(train.status == 0);
  CHECK(train.err.find("epoch 3/3") != std::string::npos);
  const TwhRun info = runTwh("model " + model.string() + " --json");
  REQUIRE(info.status == 0);
  const auto json = nlohmann::json::parse(info.out);
  CHECK(json["architecture"] == "lstm");
  CHECK(json["training"]["epochs"] == 3);
  CHECK(json["training"]["takes_train"] == 2);

  const fs::path take = folder() / "takes" / "take1_hasFingers_deep101_scale_local.bvh";
  const fs::path out = folder() / "synth.bvh";
  const TwhRun synth =
      runTwh("synth --model " + model.string() + " --bvh " + take.string() + " --wav " +
             (folder() / "takes" / "take1_deep101.wav").string() + " --out " + out.string());
  INFO(synth.err);
  REQUIRE(synth.status == 0);
  auto before = twh::readBvh(take);
  auto after = twh::readBvh(out);
  REQUIRE(before.ok());
  REQUIRE(after.ok());
  const twh::Motion& a = before->motion;
  const twh::Motion& b = after->motion;
  REQUIRE(a.values.size() == b.values.size());
  std::vector<bool> finger(a.skeleton.channelCount, false);
  for (int j : twh::inferJointRoles(a.skeleton).fingerJoints())
    for (auto index : a.skeleton.sampling[std::size_t(j)].rotationIndex)
      finger[std::size_t(index)] = true;
  std::size_t otherChanged = 0, fingerChanged = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i)
    (finger[i % a.skeleton.channelCount] ? fingerChanged : otherChanged) +=
        a.values[i] != b.values[i];
  CHECK(otherChanged == 0);
  CHECK(fingerChanged > 0);
}

TEST_CASE("twh synth refuses a file that is not a model") {
  const fs::path bogus = folder() / "bogus.twhm";
  std::ofstream(bogus) << "PK\x03\x04 not a model";
  const TwhRun run = runTwh("synth --model " + bogus.string() + " --bvh x.bvh --out y.bvh");
  CHECK(run.status == 2);
  CHECK(run.err.find("not a TWH model file (bad magic)") != std::string::npos);
  CHECK(runTwh("train --data " + folder().string()).status == 2);
}

TEST_CASE("twh synth retargets a Mixamo take at 30 fps and refuses one without a left hand") {
  const fs::path families = fs::path(TWH_TEST_DATA) / "bvh" / "families";
  const fs::path model = fs::path(TWH_RESOURCE_DIR) / "models" / "tcn-small.twhm";
  const fs::path out = folder() / "mixamo-synth.bvh";
  const TwhRun synth = runTwh("synth --model " + model.string() + " --bvh " +
                              (families / "mixamo.bvh").string() + " --out " + out.string());
  INFO(synth.err);
  REQUIRE(synth.status == 0);
  auto before = twh::readBvh(families / "mixamo.bvh");
  auto after = twh::readBvh(out);
  REQUIRE(before.ok());
  REQUIRE(after.ok());
  const twh::Motion& a = before->motion;
  const twh::Motion& b = after->motion;
  REQUIRE(b.frameCount == a.frameCount);
  CHECK(b.fps() == 30);
  std::vector<bool> finger(a.skeleton.channelCount, false);
  for (int joint : twh::inferJointRoles(a.skeleton).fingerJoints())
    for (auto index : a.skeleton.sampling[std::size_t(joint)].rotationIndex)
      finger[std::size_t(index)] = true;
  std::size_t bodyChanged = 0, fingerChanged = 0;
  for (std::size_t f = 0; f < a.frameCount; ++f)
    for (std::size_t c = 0; c < finger.size(); ++c)
      if (a.frame(f)[c] != b.frame(f)[c]) ++(finger[c] ? fingerChanged : bodyChanged);
  CHECK(bodyChanged == 0);
  CHECK(fingerChanged > 0);

  const TwhRun refused =
      runTwh("synth --model " + model.string() + " --bvh " +
             (families / "no_left_hand.bvh").string() + " --out " + out.string());
  CHECK(refused.status == 2);
  CHECK(refused.err.find("the take's skeleton has no left hand (role hand, side left), which "
                         "the model needs") != std::string::npos);

  // A roles file that takes the pelvis away refuses the same way; a bad one names its line.
  const fs::path roles = folder() / "mixamo.roles.json";
  std::ofstream(roles)
      << "{\"joints\": [{\"name\": \"mixamorig:LeftHand\", \"role\": \"other\"}]}\n";
  const TwhRun overridden =
      runTwh("synth --model " + model.string() + " --bvh " + (families / "mixamo.bvh").string() +
             " --out " + out.string() + " --roles " + roles.string());
  CHECK(overridden.status == 2);
  CHECK(overridden.err.find("has no left hand (role hand, side left)") != std::string::npos);
  std::ofstream(roles, std::ios::trunc)
      << "{\"joints\": [\n  {\"name\": \"nobody\", \"role\": \"other\"}\n]}\n";
  const TwhRun bad =
      runTwh("synth --model " + model.string() + " --bvh " + (families / "mixamo.bvh").string() +
             " --out " + out.string() + " --roles " + roles.string());
  CHECK(bad.status == 2);
  CHECK(bad.err.find(roles.string() + ":2: the skeleton has no joint \"nobody\"") !=
        std::string::npos);
}

TEST_CASE("twh synth runs the demo LSTM and VRNN in segments as closely as --exact does") {
  // 60 s: 600 frames at 10 fps, 18 segments of the VRNN and 9 of the LSTM in one batch.
  const fs::path takes = folder() / "long";
  REQUIRE(runTwh("demo " + takes.string() + " --seconds 60 --seed 5").status == 0);
  for (const char* name : {"lstm-small", "vrnn-small"}) {
    INFO(name);
    const fs::path model = fs::path(TWH_RESOURCE_DIR) / "models" / (std::string(name) + ".twhm");
    const std::string common = "synth --model " + model.string() + " --bvh " +
                               (takes / "take1_hasFingers_deep101_scale_local.bvh").string() +
                               " --wav " + (takes / "take1_deep101.wav").string() + " --seed 3";
    const TwhRun segmented = runTwh(common + " --out " + (takes / "segmented.bvh").string());
    const TwhRun exact = runTwh(common + " --exact --out " + (takes / "exact.bvh").string());
    INFO(segmented.err << exact.err);
    REQUIRE(segmented.status == 0);
    REQUIRE(exact.status == 0);
    auto a = twh::readBvh(takes / "segmented.bvh");
    auto b = twh::readBvh(takes / "exact.bvh");
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(a->motion.values.size() == b->motion.values.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < a->motion.values.size(); ++i)
      largest = std::max(largest, std::abs(double(a->motion.values[i] - b->motion.values[i])));
    CHECK(largest > 0.0);  // the segments really ran: their warm-ups start from zero states
    CHECK(largest < 0.05); // degrees
  }
}

TEST_CASE("twh bench synth measures every model on a demo take") {
  const TwhRun run = runTwh("bench synth --preset small --seconds 20 --train-steps 1 --threads 1");
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(run.out.find("demo take: 20 s, 200 frames") != std::string::npos);
  for (const char* arch : {"tcn ", "lstm ", "vrnn "})
    CHECK(run.out.find(arch) != std::string::npos);
  CHECK(run.out.find("frames/s") != std::string::npos);
  const auto last = run.out.rfind("synth x realtime (slowest model): ");
  REQUIRE(last != std::string::npos);
  CHECK(std::stod(run.out.substr(last + 34)) > 0.0);
  CHECK(runTwh("bench synth --seconds 5").status == 2);
}
