#include "app/cli/CommandLine.h"
#include "app/ml/BlasKernels.h"
#include "app/ml/MlCommands.h"
#include "core/features/ExtractFeatures.h"
#include "core/models/FingerModel.h"
#include "core/models/Matmul.h"
#include "core/models/Synthesize.h"
#include "core/synthesis/FingerEncoding.h"
#include "core/synthesis/Normalisation.h"
#include "core/synthesis/TakeFrames.h"
#include "core/takes/DemoTakeGenerator.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <iostream>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace twh::cli {

namespace {

/// Synthesis runs of the take per model, of which the median counts: single runs of a second
/// or two beside busy processes differ by up to a fifth.
constexpr int kSynthRuns = 3;

/// The middle value (the mean of the middle two of an even count); `values` not empty.
double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t half = values.size() / 2;
  return values.size() % 2 ? values[half] : 0.5 * (values[half - 1] + values[half]);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// A generated demo take (TWH skeleton at 90 fps and its voice) through the model pipeline:
/// normalised inputs and outputs at 10 fps, each normalised over the take itself.
struct BenchTake {
  Motion motion;
  SynthesisLayout layout;
  DistalAxes axes;
  std::size_t frames = 0;
  std::size_t inputDim = 0, outputDim = 0;
  std::vector<float> inputs;  ///< frames * inputDim
  std::vector<float> outputs; ///< frames * outputDim
};

Result<BenchTake> benchTake(double seconds) {
  DemoTakeOptions options;
  options.seconds = seconds;
  const DemoTake demo = generateDemoTake(options);
  auto track = extractFeatures(demo.voice);
  if (!track) return track.error();
  const FeatureTrack audio10 = resampleTrack(*track, int(kModelFps));
  auto layout =
      makeSynthesisLayout(demo.motion.skeleton, inferJointRoles(demo.motion.skeleton), "demo take");
  if (!layout) return layout.error();
  TakeFrames frames = extractTakeFrames(demo.motion, *layout, &audio10);
  DistalAxisEstimator axes(*layout);
  axes.add(frames);
  BenchTake take{demo.motion,
                 *layout,
                 axes.axes(),
                 frames.frames,
                 layout->inputDim(),
                 layout->outputDim(),
                 std::move(frames.inputs),
                 encodeOutputs(frames, *layout, axes.axes())};
  for (auto [values, dim] :
       {std::pair{&take.inputs, take.inputDim}, {&take.outputs, take.outputDim}}) {
    NormalisationBuilder stats(dim);
    stats.add(*values);
    stats.build().normalise(*values);
  }
  return take;
}

/// One batch of the model's training shape: consecutive windows of the take (wrapping
/// around), each with the history the model needs before its targets.
TrainBatch trainBatch(const BenchTake& take, const FingerModel& model) {
  TrainBatch batch;
  batch.batch = std::size_t(model.spec().batchSize);
  batch.steps = std::size_t(model.spec().trainSteps);
  batch.history = model.historyFrames();
  const std::size_t length = batch.history + batch.steps, starts = take.frames - length + 1;
  for (std::size_t b = 0; b < batch.batch; ++b) {
    const std::size_t first = (b * batch.steps) % starts;
    const auto in = std::ptrdiff_t(take.inputDim), out = std::ptrdiff_t(take.outputDim);
    batch.inputs.insert(batch.inputs.end(), take.inputs.begin() + std::ptrdiff_t(first) * in,
                        take.inputs.begin() + std::ptrdiff_t(first + length) * in);
    batch.targets.insert(batch.targets.end(),
                         take.outputs.begin() + std::ptrdiff_t(first + batch.history) * out,
                         take.outputs.begin() + std::ptrdiff_t(first + length) * out);
  }
  return batch;
}

/// Seconds of synthesizeFingers on `take` (the whole path: pipeline, model, writing back).
double synthesisSeconds(FingerSynthesizer& synthesizer, const Motion& take) {
  const auto start = std::chrono::steady_clock::now();
  auto result = synthesizeFingers(synthesizer, take, nullptr, 1, "bench take");
  return result ? secondsSince(start) : -1.0;
}

/// synthesizeFingers with an untrained model on the demo take's own skeleton and on the
/// same skeleton under other names, which goes through the retargeting (Retargeting.h).
void benchRetargeting(const BenchTake& take, Preset preset) {
  FingerSynthesizer synthesizer;
  synthesizer.model =
      createFingerModel(makeModelSpec(Architecture::Tcn, preset, take.inputDim, take.outputDim), 1);
  synthesizer.skeleton = {take.motion.skeleton, take.layout};
  synthesizer.axes = take.axes;
  synthesizer.inputs = NormalisationBuilder(take.inputDim).build();
  synthesizer.outputs = NormalisationBuilder(take.outputDim).build();
  Motion renamed = take.motion;
  for (std::string& name : renamed.skeleton.names)
    name = "rig:" + name;
  synthesisSeconds(synthesizer, take.motion); // warm-up
  const double own = synthesisSeconds(synthesizer, take.motion);
  const double retargeted = synthesisSeconds(synthesizer, renamed);
  std::printf("tcn synthesizeFingers: model's skeleton %.2f s, renamed skeleton (retargeted) "
              "%.2f s: %.2fx\n",
              own, retargeted, retargeted / own);
}

/// What one pass measures of an architecture.
struct ModelSpeed {
  Architecture architecture;
  double synthRealTime = 0;        ///< times faster than real time
  double trainFramesPerSecond = 0; ///< 0 without training steps
};

struct PassOptions {
  Preset preset;
  int trainSteps = 3;
  bool exact = false;
  double matmulGflops = 0; ///< the machine's rate, for the TCN's utilisation
  double onednnGflops = 0; ///< oneDNN's rate, for the LSTM training's utilisation
};

/// Each architecture's synthesis of the take (the median of kSynthRuns), then the median of
/// `trainSteps` timed training steps after one warm-up step, a line each.
std::vector<ModelSpeed> benchPass(const BenchTake& take, const PassOptions& options) {
  std::vector<ModelSpeed> speeds;
  const double seconds = double(take.frames) / kModelFps;
  for (Architecture arch : {Architecture::Tcn, Architecture::Lstm, Architecture::Vrnn}) {
    const ModelSpec spec = makeModelSpec(arch, options.preset, take.inputDim, take.outputDim);
    auto model = createFingerModel(spec, 1);
    model->setExactRecurrence(options.exact);
    model->synthesize({take.inputs.data(), 20 * take.inputDim}, 20, 1); // warm-up
    std::vector<double> runs;
    for (int run = 0; run < kSynthRuns; ++run) {
      const auto start = std::chrono::steady_clock::now();
      model->synthesize(take.inputs, take.frames, 1);
      runs.push_back(secondsSince(start));
    }
    ModelSpeed speed{arch, seconds / median(runs), 0.0};
    std::printf("%-5s %-6s %10zu parameters  synth %8.1fx real time", architectureName(arch),
                presetName(options.preset), model->parameterCount(), speed.synthRealTime);
    if (arch == Architecture::Tcn && options.matmulGflops > 0) {
      // A convolution uses each weight once per output frame: a multiply and an add.
      const double useful = 2.0 * double(model->parameterCount()) * double(take.frames) *
                            speed.synthRealTime / seconds / 1e9;
      std::printf(" (%.0f useful GFLOP/s, %.0f%% of the matmul rate)", useful,
                  100.0 * useful / options.matmulGflops);
    }
    if (options.trainSteps > 0) {
      const TrainBatch batch = trainBatch(take, *model);
      model->trainStep(batch, 1.0);
      std::vector<double> steps;
      for (int s = 0; s < options.trainSteps; ++s) {
        const auto trainStart = std::chrono::steady_clock::now();
        model->trainStep(batch, 1.0);
        steps.push_back(secondsSince(trainStart));
      }
      const double perStep = median(steps);
      speed.trainFramesPerSecond = double(batch.batch * batch.steps) / perStep;
      std::printf("  train %.3f s/step (%zu x %zu frames): %.0f frames/s", perStep, batch.batch,
                  batch.steps, speed.trainFramesPerSecond);
      if (arch == Architecture::Lstm && options.onednnGflops > 0) {
        // Each weight multiplies once per frame forward and twice backward (the input's and
        // the weight's gradients): 6 FLOPs per parameter and frame.
        const double useful =
            6.0 * double(model->parameterCount()) * speed.trainFramesPerSecond / 1e9;
        std::printf(" (%.0f useful GFLOP/s, %.0f%% of oneDNN's matmul rate)", useful,
                    100.0 * useful / options.onednnGflops);
      }
    }
    std::printf("\n");
    std::fflush(stdout);
    speeds.push_back(speed);
  }
  return speeds;
}

/// Busy processes beside the pass, as the measurements had them: `yes > /dev/null`,
/// one per compute thread, until the object goes (they are killed, and die with this
/// process if it is killed first). A child that cannot run `yes` spins instead.
class BusyProcesses {
public:
  explicit BusyProcesses(int count) {
    for (int i = 0; i < count; ++i) {
      const pid_t child = fork();
      if (child == 0) {
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        const int null = open("/dev/null", O_WRONLY);
        if (null >= 0) dup2(null, STDOUT_FILENO);
        execlp("yes", "yes", static_cast<char*>(nullptr));
        volatile unsigned long spin = 0;
        for (;;)
          spin = spin + 1;
      }
      if (child > 0) children_.push_back(child);
    }
    // Let the scheduler spread them before anything is timed.
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  ~BusyProcesses() {
    for (pid_t child : children_) {
      kill(child, SIGKILL);
      waitpid(child, nullptr, 0);
    }
  }
  BusyProcesses(const BusyProcesses&) = delete;
  BusyProcesses& operator=(const BusyProcesses&) = delete;

private:
  std::vector<pid_t> children_;
};

/// Per architecture, the idle and loaded speeds and their ratio; last, the worst ratio.
void printFairness(const std::vector<ModelSpeed>& idle, const std::vector<ModelSpeed>& loaded) {
  double worst = 1e30;
  for (std::size_t i = 0; i < idle.size(); ++i) {
    const double synth = loaded[i].synthRealTime / idle[i].synthRealTime;
    worst = std::min(worst, synth);
    std::printf("%-5s synth %.1fx idle, %.1fx loaded: %.2f", architectureName(idle[i].architecture),
                idle[i].synthRealTime, loaded[i].synthRealTime, synth);
    if (idle[i].trainFramesPerSecond > 0) {
      const double train = loaded[i].trainFramesPerSecond / idle[i].trainFramesPerSecond;
      worst = std::min(worst, train);
      std::printf("; train %.0f frames/s idle, %.0f loaded: %.2f", idle[i].trainFramesPerSecond,
                  loaded[i].trainFramesPerSecond, train);
    }
    std::printf("\n");
  }
  std::printf("synth fairness (worst ratio): %.2f\n", worst);
}

} // namespace

int runBenchSynth(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh bench synth [--seconds S] [--preset paper|small] [--threads N] [--train-steps N] "
      "[--exact]",
      "Inference speed of each architecture on a generated demo take of S seconds (default\n"
      "600: the TWH skeleton at 90 fps and its voice, through the model pipeline to 6,000\n"
      "frames at 10 fps), as times faster than real time (the median of 3 runs), next to the\n"
      "matrix-multiply rates of libtorch and oneDNN measured in the same run; then training\n"
      "throughput in frames per second (one warm-up step, then the median of --train-steps\n"
      "timed Adam steps on one batch of the take's windows); last,\n"
      "the whole synthesis path of the TCN on the take's own skeleton against the same\n"
      "skeleton under other names, which is retargeted to the model's. With --contention,\n"
      "the models' pass runs again beside `yes > /dev/null` processes (one per thread) that it\n"
      "starts and stops itself, and each speed is given idle and loaded with their ratio; the last "
      "line\n"
      "is then `synth fairness (worst ratio): X`.",
      {{"seconds", "S", "take length, 20 to 7200 (default 600)"},
       {"preset", "P", "paper (default) or small"},
       {"threads", "N", "compute threads, 1 to 64 (default 2)"},
       {"train-steps", "N", "timed training steps per model, 0 to 100 (default 3)"},
       {"exact", "", "LSTM and VRNN run frame after frame (see twh synth --help)"},
       {"contention", "", "then again beside as many busy processes as threads, with the ratios"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  std::string error;
  double seconds = 600, trainSteps = 3, threadsWanted = 0;
  if (cmd.has("seconds") && !(seconds = cmd.number("seconds", 20, 7200, error).value_or(0)))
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
  const double gflops = measureMatmulGflops(2000, 5);
  const std::string kernels = blasCoreName();
  std::printf("threads %d, matmul 2000^3: %.1f GFLOP/s%s\n", threads, gflops,
              kernels.empty() ? "" : (", OpenBLAS kernels " + kernels).c_str());
  const double onednnGflops = measureOnednnMatmulGflops(2000, 5);
  std::printf("oneDNN matmul 2000^3 (the LSTM's training products): %.1f GFLOP/s, kernels %s\n",
              onednnGflops, matmulKernels().c_str());
  const auto prepareStart = std::chrono::steady_clock::now();
  const auto take = benchTake(seconds);
  if (!take) return failUsage(take.error().text());
  std::printf("demo take: %.0f s, %zu frames at 10 fps (generated and featurised in %.1f s)\n",
              seconds, take->frames, secondsSince(prepareStart));
  std::fflush(stdout);
  const PassOptions pass{*preset, int(trainSteps), cmd.has("exact"), gflops, onednnGflops};
  const std::vector<ModelSpeed> idle = benchPass(*take, pass);
  double slowest = 1e30;
  for (const ModelSpeed& speed : idle)
    slowest = std::min(slowest, speed.synthRealTime);
  std::printf("synth x realtime (slowest model): %.1f\n", slowest);
  benchRetargeting(*take, *preset);
  if (cmd.has("contention")) {
    std::printf("with %d busy processes (yes > /dev/null) beside it:\n", threads);
    std::fflush(stdout);
    std::vector<ModelSpeed> loaded;
    {
      const BusyProcesses busy(threads);
      loaded = benchPass(*take, pass);
    }
    printFairness(idle, loaded);
  }
  return 0;
}

} // namespace twh::cli
