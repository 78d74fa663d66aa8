#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/models/FingerModel.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>

namespace twh::cli {

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<float> normalNoise(std::size_t count, std::mt19937& random) {
  std::normal_distribution<float> normal;
  std::vector<float> out(count);
  for (float& v : out)
    v = normal(random);
  return out;
}

} // namespace

int runBenchSynth(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh bench synth [--seconds S] [--preset paper|small] [--threads N] [--train-steps N]",
      "Inference speed of each architecture on a take of S seconds (default 600: 6,000\n"
      "frames at 10 fps of normalised inputs), as times faster than real time, next to the\n"
      "matrix-multiply rate measured in the same run; then training throughput in frames\n"
      "per second (one warm-up step, then --train-steps timed Adam steps on one batch).",
      {{"seconds", "S", "take length, 10 to 7200 (default 600)"},
       {"preset", "P", "paper (default) or small"},
       {"threads", "N", "compute threads, 1 to 64 (default 2)"},
       {"train-steps", "N", "timed training steps per model, 0 to 100 (default 2)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  std::string error;
  double seconds = 600, trainSteps = 2, threadsWanted = 0;
  if (cmd.has("seconds") && !(seconds = cmd.number("seconds", 10, 7200, error).value_or(0)))
    return failUsage(error);
  if (cmd.has("threads") && !(threadsWanted = cmd.number("threads", 1, 64, error).value_or(0)))
    return failUsage(error);
  if (cmd.has("train-steps")) {
    const auto n = cmd.number("train-steps", 0, 100, error);
    if (!n) return failUsage(error);
    trainSteps = *n;
  }
  const auto preset = parsePreset(cmd.value("preset").value_or("paper"));
  if (!preset) return failUsage("--preset must be paper or small");
  const int threads = configureThreads(int(threadsWanted));
  const double gflops = measureMatmulGflops(2000, 3);
  std::printf("threads %d, matmul 2000^3: %.1f GFLOP/s\n", threads, gflops);
  const auto frames = std::size_t(seconds * 10.0);
  std::mt19937 random(1);
  const std::vector<float> inputs = normalNoise(frames * 184, random);
  double slowest = 1e30;
  for (Architecture arch : {Architecture::Tcn, Architecture::Lstm, Architecture::Vrnn}) {
    const ModelSpec spec = makeModelSpec(arch, *preset);
    auto model = createFingerModel(spec, 1);
    model->synthesize({inputs.data(), 20 * 184}, 20, 1); // warm-up
    const auto start = std::chrono::steady_clock::now();
    model->synthesize(inputs, frames, 1);
    const double ratio = seconds / secondsSince(start);
    slowest = std::min(slowest, ratio);
    std::printf("%-5s %-6s %10zu parameters  synth %8.1fx real time", architectureName(arch),
                presetName(*preset), model->parameterCount(), ratio);
    if (trainSteps > 0) {
      TrainBatch batch;
      batch.batch = std::size_t(spec.batchSize);
      batch.steps = std::size_t(spec.trainSteps);
      batch.history = model->historyFrames();
      batch.inputs = normalNoise(batch.batch * (batch.history + batch.steps) * 184, random);
      batch.targets = normalNoise(batch.batch * batch.steps * 136, random);
      model->trainStep(batch, 1.0);
      const auto trainStart = std::chrono::steady_clock::now();
      for (int s = 0; s < int(trainSteps); ++s)
        model->trainStep(batch, 1.0);
      const double perStep = secondsSince(trainStart) / trainSteps;
      std::printf("  train %.3f s/step (%zu x %zu frames): %.0f frames/s", perStep, batch.batch,
                  batch.steps, double(batch.batch * batch.steps) / perStep);
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("synth x realtime (slowest model): %.1f\n", slowest);
  return 0;
}

} // namespace twh::cli
