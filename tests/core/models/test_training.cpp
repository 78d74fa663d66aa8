#include "core/features/ExtractFeatures.h"
#include "core/models/Synthesize.h"
#include "core/models/Trainer.h"
#include "core/motion/BvhReader.h"
#include "core/synthesis/FingerMetrics.h"
#include "core/synthesis/FingerWriter.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/core/models/TwhLayout.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

using namespace twh;
using namespace twh::test;
namespace fs = std::filesystem;

namespace {

struct DemoSet {
  fs::path dir;
  std::vector<TrainingTake> takes;
  DemoSet() : dir(fs::temp_directory_path() / ("twh-test-train-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (int n = 1; n <= 4; ++n) {
      DemoTakeOptions options;
      options.seconds = 25;
      options.seed = 11;
      options.takeNumber = n;
      options.fingers = n != 4;
      auto paths = writeDemoTake(dir, options);
      REQUIRE(paths.ok());
      takes.push_back({paths->bvh, paths->wav});
    }
  }
  ~DemoSet() { fs::remove_all(dir); }
};

DemoSet& demoSet() {
  static DemoSet set;
  return set;
}

} // namespace

TEST_CASE("a short training run lowers the loss and skips takes without fingers") {
  for (Architecture arch : {Architecture::Tcn, Architecture::Vrnn}) {
    INFO(architectureName(arch));
    TrainOptions options;
    options.architecture = arch;
    options.epochs = 20;
    options.cacheFolder = demoSet().dir / "cache";
    std::vector<std::string> notes;
    options.note = [&](const std::string& text) { notes.push_back(text); };
    int reports = 0;
    options.progress = [&](const TrainProgress& p) { reports += p.epochDone; };
    auto trained = trainFingerModel(demoSet().takes, options);
    REQUIRE(trained.ok());
    CHECK(reports == 20);
    REQUIRE(notes.size() == 1);
    CHECK(notes[0] == "skipping take4_noFingers_deep104_scale_local.bvh: no finger capture");
    const auto summary = nlohmann::json::parse(trained->trainingJson);
    CHECK(summary["takes_train"] == 2);
    CHECK(summary["takes_validation"] == 1);
    const auto losses = summary["train_mse"].get<std::vector<double>>();
    REQUIRE(losses.size() == 20);
    CAPTURE(losses);
    CHECK(losses.back() < 0.9 * losses.front());
    const auto validation = summary["validation_loss"].get<std::vector<double>>();
    CHECK(summary["best_validation_loss"].get<double>() ==
          *std::min_element(validation.begin(), validation.end()));
  }
}

TEST_CASE("training is deterministic for a seed") {
  TrainOptions options;
  options.architecture = Architecture::Lstm;
  options.epochs = 1;
  options.seed = 5;
  options.cacheFolder = demoSet().dir / "cache";
  auto a = trainFingerModel(demoSet().takes, options);
  auto b = trainFingerModel(demoSet().takes, options);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  const auto pa = a->model->parameters(), pb = b->model->parameters();
  REQUIRE(pa.size() == pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i)
    CHECK(std::equal(pa[i].data, pa[i].data + pa[i].count, pb[i].data));
}

TEST_CASE("nothing to train on is refused") {
  TrainOptions options;
  options.cacheFolder = demoSet().dir / "cache";
  auto trained = trainFingerModel({demoSet().takes.back()}, options);
  REQUIRE_FALSE(trained.ok());
  CHECK(trained.error().message == "no take with finger capture to train on");
}

TEST_CASE("synthesis replaces finger rotations and nothing else") {
  TrainOptions options;
  options.architecture = Architecture::Lstm;
  options.epochs = 1;
  options.cacheFolder = demoSet().dir / "cache";
  auto trained = trainFingerModel(demoSet().takes, options);
  REQUIRE(trained.ok());
  auto take = readBvh(demoSet().takes[0].bvh);
  REQUIRE(take.ok());
  const Motion& motion = take->motion;
  auto synthesized = synthesizeFingers(*trained, motion, nullptr, 1, "take1.bvh");
  REQUIRE(synthesized.ok());
  REQUIRE(synthesized->frameCount == motion.frameCount);
  const SynthesisLayout* joints = &twhLayout();
  std::vector<bool> finger(motion.skeleton.channelCount, false);
  for (int j : joints->fingers)
    for (auto index : motion.skeleton.sampling[std::size_t(j)].rotationIndex)
      finger[std::size_t(index)] = true;
  std::size_t changedOther = 0, changedFinger = 0;
  for (std::size_t f = 0; f < motion.frameCount; ++f)
    for (std::size_t c = 0; c < finger.size(); ++c) {
      const bool changed = synthesized->frame(f)[c] != motion.frame(f)[c];
      (finger[c] ? changedFinger : changedOther) += changed;
    }
  CHECK(changedOther == 0);
  CHECK(changedFinger > motion.frameCount);
}

TEST_CASE("each shipped demo model beats the mean pose on held-out demo takes") {
  DemoTakeOptions options;
  options.seconds = 40;
  options.seed = 4242; // the demo models were trained on seed 1
  const DemoTake take = generateDemoTake(options);
  auto features = extractFeatures(take.voice);
  REQUIRE(features.ok());
  const FeatureTrack audio10 = resampleTrack(*features, 10);
  for (const char* name : {"tcn", "lstm", "vrnn"}) {
    INFO(name);
    const fs::path file =
        fs::path(TWH_RESOURCE_DIR) / "models" / (std::string(name) + "-small.twhm");
    auto synthesizer = loadModelFile(file);
    REQUIRE(synthesizer.ok());
    auto synthesized = synthesizeFingers(*synthesizer, take.motion, &audio10, 1, "held-out");
    REQUIRE(synthesized.ok());
    // The mean pose: the training mean of the outputs, on every frame.
    const std::size_t frames = 10;
    std::vector<float> mean;
    for (std::size_t f = 0; f < frames; ++f)
      mean.insert(mean.end(), synthesizer->outputs.mean.begin(), synthesizer->outputs.mean.end());
    auto meanPose = writeFingerRotations(
        take.motion, twhLayout().fingers,
        decodeFingerRotations(mean, kOutputDim, frames, twhLayout(), synthesizer->axes), frames);
    REQUIRE(meanPose.ok());
    const double model = *fingerAngleErrorDegrees(*synthesized, take.motion);
    const double baseline = *fingerAngleErrorDegrees(*meanPose, take.motion);
    CAPTURE(model, baseline);
    CHECK(model < 0.8 * baseline);
  }
}
