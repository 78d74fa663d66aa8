#include "core/models/FingertipLoss.h"
#include "core/models/Synthesize.h"
#include "core/models/Trainer.h"
#include "core/motion/BvhReader.h"
#include "core/synthesis/FingerMetrics.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/core/models/TwhLayout.h"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

using namespace twh;
using namespace twh::test;
namespace fs = std::filesystem;

namespace {

struct IkSet {
  fs::path dir = fs::temp_directory_path() / ("twh-test-ik-" + std::to_string(::getpid()));
  std::vector<TrainingTake> takes;
  IkSet() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (int n = 1; n <= 3; ++n) {
      DemoTakeOptions options;
      options.seconds = 25;
      options.seed = 17;
      options.takeNumber = n;
      auto paths = writeDemoTake(dir, options);
      REQUIRE(paths.ok());
      takes.push_back({paths->bvh, std::nullopt});
    }
  }
  ~IkSet() { fs::remove_all(dir); }
};

const IkSet& ikSet() {
  static const IkSet set;
  return set;
}

double tipErrorCm(FingerSynthesizer& synthesizer, const Motion& take) {
  auto synthesized = synthesizeFingers(synthesizer, take, nullptr, 1, "take");
  REQUIRE(synthesized.ok());
  FingerScoreAccumulator scores;
  REQUIRE(scores.add(*synthesized, take, twhLayout(), "take").ok());
  return scores.scores().tipErrorCm;
}

} // namespace

TEST_CASE("the TCN's fingertip loss equals forward kinematics of the decoded outputs") {
  DemoTakeOptions options;
  options.seconds = 8;
  options.seed = 23;
  const Motion motion = generateDemoMotion(options);
  const TakeFrames taken = extractTakeFrames(motion, twhLayout(), nullptr);
  const TakeFrames* frames = &taken;
  auto chains = readFingerChains(motion, twhLayout(), "demo");
  REQUIRE(chains.ok());
  DistalAxisEstimator estimator(twhLayout());
  estimator.add(*frames);
  FingertipLoss loss;
  loss.weight = 0.5;
  loss.layout = twhLayout();
  loss.chains = *chains;
  loss.axes = estimator.axes();
  NormalisationBuilder inputStats(kInputDim), outputStats(kOutputDim);
  std::vector<float> targets = encodeOutputs(*frames, twhLayout(), loss.axes);
  inputStats.add(frames->inputs);
  outputStats.add(targets);
  const Normalisation inputs = inputStats.build();
  loss.outputs = outputStats.build();
  loss.outputs.normalise(targets);
  std::vector<float> normalisedInputs = frames->inputs;
  inputs.normalise(normalisedInputs);

  auto model = createFingerModel(twhModelSpec(Architecture::Tcn, Preset::Small), 3);
  REQUIRE_FALSE(model->useFingertipLoss(loss).has_value());
  const std::size_t n = frames->frames;
  std::vector<float> outputs = model->synthesize(normalisedInputs, n, 0);
  // The same frames as one training window: 99 zero (mean) frames of history first.
  TrainBatch batch;
  batch.batch = 1;
  batch.steps = n;
  batch.history = model->historyFrames();
  batch.inputs.assign(batch.history * kInputDim, 0.0f);
  batch.inputs.insert(batch.inputs.end(), normalisedInputs.begin(), normalisedInputs.end());
  batch.targets = targets;
  const TrainLoss evaluated = model->evaluate(batch, 0.0);

  double mse = 0.0;
  for (std::size_t i = 0; i < outputs.size(); ++i)
    mse += (double(outputs[i]) - targets[i]) * (double(outputs[i]) - targets[i]);
  mse /= double(outputs.size());
  std::vector<float> a = outputs, b = targets;
  loss.outputs.denormalise(a, kOutputDim);
  loss.outputs.denormalise(b, kOutputDim);
  const auto ra = decodeFingerRotations(a, kOutputDim, n, twhLayout(), loss.axes);
  const auto rb = decodeFingerRotations(b, kOutputDim, n, twhLayout(), loss.axes);
  double tips = 0.0;
  for (std::size_t f = 0; f < n; ++f) {
    const auto ta = fingertipPositions(
        *chains, twhLayout(), std::span(ra.data() + f * kFingerJointCount, kFingerJointCount));
    const auto tb = fingertipPositions(
        *chains, twhLayout(), std::span(rb.data() + f * kFingerJointCount, kFingerJointCount));
    for (std::size_t k = 0; k < kFingertipCount; ++k)
      tips += glm::dot(ta[k] - tb[k], ta[k] - tb[k]);
  }
  tips /= double(n * kFingertipCount);
  CAPTURE(mse, tips);
  REQUIRE(tips > 0.01);
  CHECK(evaluated.total == Approx(mse + 0.5 * tips).epsilon(1e-4));
}

TEST_CASE("training with the fingertip loss lowers the fingertip error from its start") {
  TrainOptions options;
  options.architecture = Architecture::Tcn;
  options.epochs = 15;
  options.seed = 9;
  options.ikWeight = 0.1;
  options.cacheFolder = ikSet().dir / "cache";
  auto trained = trainFingerModel(ikSet().takes, options);
  REQUIRE(trained.ok());
  const auto summary = nlohmann::json::parse(trained->trainingJson);
  CHECK(summary["ik_weight"] == 0.1);
  CHECK(summary["fingertip_loss"]["skeleton"] == ikSet().takes.front().bvh.filename().string());

  // The start: the same spec and seed give the initial weights, with the trained data
  // statistics around them.
  FingerSynthesizer start;
  start.model = createFingerModel(trained->model->spec(), options.seed);
  start.axes = trained->axes;
  start.inputs = trained->inputs;
  start.outputs = trained->outputs;
  auto take = readBvh(ikSet().takes.front().bvh);
  REQUIRE(take.ok());
  const double before = tipErrorCm(start, take->motion);
  const double after = tipErrorCm(*trained, take->motion);
  CAPTURE(before, after);
  CHECK(after < 0.8 * before);
}

TEST_CASE("only the TCN takes the fingertip loss, and only with a positive weight") {
  FingertipLoss loss;
  loss.layout = twhLayout();
  loss.outputs.mean.assign(kOutputDim, 0.0f);
  loss.outputs.std.assign(kOutputDim, 1.0f);
  auto lstm = createFingerModel(twhModelSpec(Architecture::Lstm, Preset::Small), 1);
  loss.weight = 1.0;
  CHECK(lstm->useFingertipLoss(loss) ==
        std::optional<std::string>("the fingertip-position loss is for the TCN only, not lstm"));
  auto tcn = createFingerModel(twhModelSpec(Architecture::Tcn, Preset::Small), 1);
  loss.weight = 0.0;
  CHECK(tcn->useFingertipLoss(loss) ==
        std::optional<std::string>("the fingertip-loss weight must be positive"));
}
