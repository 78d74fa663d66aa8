#include "core/models/CheckpointFile.h"
#include "core/models/Trainer.h"
#include "core/takes/DemoTakeGenerator.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

using namespace twh;
namespace fs = std::filesystem;

namespace {

struct ShortDemoSet {
  fs::path dir;
  std::vector<TrainingTake> takes;
  ShortDemoSet()
      : dir(fs::temp_directory_path() / ("twh-test-checkpoint-" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (int n = 1; n <= 3; ++n) {
      DemoTakeOptions options;
      options.seconds = 40;
      options.seed = 21;
      options.takeNumber = n;
      auto paths = writeDemoTake(dir, options);
      REQUIRE(paths.ok());
      takes.push_back({paths->bvh, paths->wav});
    }
  }
  ~ShortDemoSet() { fs::remove_all(dir); }
};

const ShortDemoSet& demoSet() {
  static const ShortDemoSet set;
  return set;
}

TrainOptions optionsFor(Architecture arch, const std::string& checkpoint, int epochs) {
  TrainOptions options;
  options.architecture = arch;
  options.epochs = epochs;
  options.seed = 9;
  options.cacheFolder = demoSet().dir / "cache";
  options.checkpoint = demoSet().dir / checkpoint;
  return options;
}

std::vector<std::vector<float>> parametersOf(FingerSynthesizer& trained) {
  std::vector<std::vector<float>> out;
  for (const ParameterView& p : trained.model->parameters())
    out.emplace_back(p.data, p.data + p.count);
  return out;
}

nlohmann::json summaryOf(const FingerSynthesizer& trained) {
  return nlohmann::json::parse(trained.trainingJson);
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

} // namespace

TEST_CASE("resuming from a checkpoint gives the parameters of an uninterrupted run") {
  for (Architecture arch : {Architecture::Tcn, Architecture::Vrnn}) {
    INFO(architectureName(arch));
    auto straight = trainFingerModel(demoSet().takes, optionsFor(arch, "straight.ckpt", 2));
    REQUIRE(straight.ok());
    const auto expected = parametersOf(*straight);
    const std::size_t steps = summaryOf(*straight)["steps"];
    REQUIRE(steps >= 4);

    // Stopped after epoch 1, then resumed with --epochs 2.
    auto first = trainFingerModel(demoSet().takes, optionsFor(arch, "epoch.ckpt", 1));
    REQUIRE(first.ok());
    TrainOptions resumed = optionsFor(arch, "epoch.ckpt", 2);
    resumed.resume = true;
    std::vector<std::string> notes;
    resumed.note = [&](const std::string& text) { notes.push_back(text); };
    auto second = trainFingerModel(demoSet().takes, resumed);
    REQUIRE(second.ok());
    CHECK(notes.back() == "resuming at epoch 2, batch 0, step " + std::to_string(steps / 2));
    CHECK(parametersOf(*second) == expected);
    CHECK(summaryOf(*second)["train_loss"] == summaryOf(*straight)["train_loss"]);
    CHECK(summaryOf(*second)["validation_loss"] == summaryOf(*straight)["validation_loss"]);
    CHECK(summaryOf(*second)["steps"] == steps);

    // Stopped within epoch 1 (after one step), then resumed.
    TrainOptions interrupted = optionsFor(arch, "step.ckpt", 2);
    interrupted.maxSteps = 1;
    REQUIRE(trainFingerModel(demoSet().takes, interrupted).ok());
    TrainOptions continued = optionsFor(arch, "step.ckpt", 2);
    continued.resume = true;
    auto rest = trainFingerModel(demoSet().takes, continued);
    REQUIRE(rest.ok());
    CHECK(parametersOf(*rest) == expected);
    CHECK(summaryOf(*rest)["train_loss"] == summaryOf(*straight)["train_loss"]);
  }
}

TEST_CASE("a damaged checkpoint is refused with the reason") {
  const fs::path file = demoSet().dir / "damaged.ckpt";
  REQUIRE(
      trainFingerModel(demoSet().takes, optionsFor(Architecture::Lstm, "damaged.ckpt", 1)).ok());
  const std::string bytes = test::readText(file);
  REQUIRE(readCheckpointFile(file).ok());
  TrainOptions resume = optionsFor(Architecture::Lstm, "damaged.ckpt", 2);
  resume.resume = true;

  writeBytes(file, bytes.substr(0, bytes.size() - 100));
  auto truncated = trainFingerModel(demoSet().takes, resume);
  REQUIRE_FALSE(truncated.ok());
  CHECK_THAT(truncated.error().text(),
             Catch::StartsWith(file.string() + ": truncated or padded checkpoint: "));

  std::string flipped = bytes;
  flipped[flipped.size() - 7] ^= 0x10;
  writeBytes(file, flipped);
  auto damaged = trainFingerModel(demoSet().takes, resume);
  REQUIRE_FALSE(damaged.ok());
  CHECK(damaged.error().text() ==
        file.string() + ": checkpoint data checksum mismatch (damaged file)");

  writeBytes(file, bytes.substr(0, 30));
  CHECK(readCheckpointFile(file).error().message == "truncated checkpoint (header)");
  writeBytes(file, "TWHMODEL" + bytes.substr(8));
  CHECK(readCheckpointFile(file).error().message == "not a TWH training checkpoint (bad magic)");
  std::string future = bytes;
  future[8] = 7;
  writeBytes(file, future);
  CHECK(readCheckpointFile(file).error().message ==
        "checkpoint version 7 is newer than what this build reads (1)");
  fs::remove(file);
  CHECK(trainFingerModel(demoSet().takes, resume).error().message == "cannot open checkpoint");
}

TEST_CASE("resuming refuses other options or other data") {
  REQUIRE(trainFingerModel(demoSet().takes, optionsFor(Architecture::Lstm, "other.ckpt", 1)).ok());
  const std::string file = (demoSet().dir / "other.ckpt").string();

  TrainOptions seed = optionsFor(Architecture::Lstm, "other.ckpt", 2);
  seed.resume = true;
  seed.seed = 10;
  CHECK(trainFingerModel(demoSet().takes, seed).error().text() ==
        file + ": cannot resume: the checkpoint was made with seed 9, this run has 10");

  TrainOptions arch = optionsFor(Architecture::Tcn, "other.ckpt", 2);
  arch.resume = true;
  CHECK(trainFingerModel(demoSet().takes, arch).error().text() ==
        file + ": cannot resume: the checkpoint was made with architecture \"lstm\", this run "
               "has \"tcn\"");

  TrainOptions data = optionsFor(Architecture::Lstm, "other.ckpt", 2);
  data.resume = true;
  std::vector<TrainingTake> fewer(demoSet().takes.begin(), demoSet().takes.end() - 1);
  const auto refused = trainFingerModel(fewer, data);
  REQUIRE_FALSE(refused.ok());
  CHECK_THAT(refused.error().text(),
             Catch::StartsWith(file + ": cannot resume: the data differ: "));

  TrainOptions fewerEpochs = optionsFor(Architecture::Lstm, "other.ckpt", 1);
  fewerEpochs.resume = true;
  REQUIRE(trainFingerModel(demoSet().takes, fewerEpochs).ok()); // nothing left to do
  TrainOptions none = optionsFor(Architecture::Lstm, "missing.ckpt", 2);
  none.resume = true;
  CHECK(trainFingerModel(demoSet().takes, none).error().message == "cannot open checkpoint");
}
