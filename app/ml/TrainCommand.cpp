#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/models/Trainer.h"
#include "core/takes/TakeScanner.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace twh::cli {

namespace {

std::string duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  return text;
}

} // namespace

int runTrain(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh train --arch tcn|lstm|vrnn --data DIR --out FILE [--preset paper|small] [--epochs N]\n"
      "          [--seed N] [--threads N] [--cache DIR]",
      "Trains a finger-synthesis model on every take in DIR (scanned as twh scan does) with\n"
      "Adam, learning rate 1e-3, on batches of windows at 10 fps. Takes are split into\n"
      "training and validation by take; the epoch with the best validation loss is kept.\n"
      "Takes without finger capture are skipped with a note. Features are cached per take\n"
      "(default DIR/.twh-cache), so later runs start at once. Same seed, same model.",
      {{"arch", "A", "tcn, lstm or vrnn"},
       {"data", "DIR", "folder of takes (BVH + WAV)"},
       {"out", "FILE", "model file to write (.twhm)"},
       {"preset", "P", "paper (the paper's sizes) or small (default)"},
       {"epochs", "N", "passes over the training takes, 1 to 100000 (default 20)"},
       {"seed", "N", "seed of initialisation, split and batches (default 1)"},
       {"threads", "N", "compute threads, 1 to 64 (default 2)"},
       {"cache", "DIR", "feature cache folder (default DIR/.twh-cache)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  for (const char* required : {"arch", "data", "out"})
    if (!cmd.has(required))
      return failUsage(std::string("train needs --") + required + " (see twh train --help)");
  TrainOptions options;
  const auto arch = parseArchitecture(*cmd.value("arch"));
  if (!arch) return failUsage("--arch must be tcn, lstm or vrnn, not '" + *cmd.value("arch") + "'");
  options.architecture = *arch;
  const auto preset = parsePreset(cmd.value("preset").value_or("small"));
  if (!preset) return failUsage("--preset must be paper or small");
  options.preset = *preset;
  std::string error;
  if (cmd.has("epochs")) {
    const auto epochs = cmd.number("epochs", 1, 100000, error);
    if (!epochs) return failUsage(error);
    options.epochs = int(*epochs);
  }
  if (cmd.has("seed")) {
    const auto seed = cmd.number("seed", 0, 9007199254740992.0, error);
    if (!seed) return failUsage(error);
    options.seed = std::uint64_t(*seed);
  }
  int threads = 0;
  if (cmd.has("threads")) {
    const auto n = cmd.number("threads", 1, 64, error);
    if (!n) return failUsage(error);
    threads = int(*n);
  }
  const std::filesystem::path data = *cmd.value("data");
  options.cacheFolder =
      cmd.value("cache") ? std::filesystem::path(*cmd.value("cache")) : data / ".twh-cache";

  auto scan = scanTakes(data);
  if (!scan) return failUsage(scan.error().text());
  std::vector<TrainingTake> takes;
  for (const Take& take : scan->takes)
    for (const TakeParticipant& p : take.participants) {
      if (p.fingers == FingerCapture::Excluded) {
        std::cerr << "note: skipping " << p.bvh.filename().string()
                  << ": marked without finger capture\n";
        continue;
      }
      takes.push_back({p.bvh, p.wav});
    }
  threads = configureThreads(threads);
  std::cerr << "training " << architectureName(options.architecture) << " ("
            << presetName(options.preset) << ") on " << takes.size() << " participant takes, "
            << options.epochs << " epochs, " << threads << " threads\n";
  options.note = [](const std::string& text) { std::cerr << "note: " << text << "\n"; };
  options.progress = [](const TrainProgress& p) {
    if (!p.epochDone) return;
    std::fprintf(stderr, "epoch %d/%d  train %.4f  validation %.4f  eta %s\n", p.epoch, p.epochs,
                 p.trainLoss, p.validationLoss, duration(p.etaSeconds).c_str());
  };
  auto trained = trainFingerModel(takes, options);
  if (!trained) return failUsage(trained.error().text());
  auto summary = nlohmann::ordered_json::parse(trained->trainingJson);
  summary["data"] = std::filesystem::absolute(data).lexically_normal().string();
  summary["threads"] = threads;
  trained->trainingJson = summary.dump();
  if (auto saved = saveModelFile(*cmd.value("out"), *trained); !saved)
    return failUsage(saved.error().text());
  std::cerr << "best epoch " << summary["best_epoch"] << " (validation "
            << summary["best_validation_loss"] << "), " << trained->model->parameterCount()
            << " parameters, " << duration(summary["seconds"].get<double>()) << "; wrote "
            << *cmd.value("out") << "\n";
  return 0;
}

} // namespace twh::cli
