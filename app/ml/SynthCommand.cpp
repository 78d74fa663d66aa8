#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/features/ExtractFeatures.h"
#include "core/models/Synthesize.h"
#include "core/motion/BvhWriter.h"

#include <chrono>
#include <iostream>

namespace twh::cli {

int runSynth(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh synth --model FILE --bvh TAKE.bvh [--wav TAKE.wav] --out OUT.bvh [--seed N] [--threads "
      "N] [--exact] [--roles FILE]",
      "Replaces the finger rotations of a take by the model's synthesis (from the upper body\n"
      "and, with --wav, the voice) and writes the result; every other channel is copied\n"
      "exactly. The VRNN samples with --seed (same seed, same fingers). The LSTM and the\n"
      "VRNN run over overlapping segments of the take side by side (each with a warm-up of\n"
      "one training window), or with --exact frame after frame over the whole take (several\n"
      "times slower).",
      {{"model", "FILE", "trained model (.twhm)"},
       {"bvh", "FILE", "the take's motion"},
       {"wav", "FILE", "the take's audio (without it the voice inputs are silent)"},
       {"out", "FILE", "BVH to write"},
       {"seed", "N", "VRNN sampling seed (default 1)"},
       {"threads", "N", "compute threads, 1 to 64 (default 2)"},
       {"exact", "", "LSTM and VRNN: run frame after frame over the whole take"},
       {"roles", "FILE",
        "roles file for the take's skeleton (see twh skeleton); default TAKE.bvh.roles.json if "
        "there"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  for (const char* required : {"model", "bvh", "out"})
    if (!cmd.has(required))
      return failUsage(std::string("synth needs --") + required + " (see twh synth --help)");
  std::string error;
  const auto seedOrNone = seedOption(cmd, error);
  if (!seedOrNone) return failUsage(error);
  const std::uint64_t seed = *seedOrNone;
  const auto threads = threadsOption(cmd, error);
  if (!threads) return failUsage(error);
  configureThreads(*threads);
  auto synthesizer = loadModelFile(*cmd.value("model"));
  if (!synthesizer) return failUsage(synthesizer.error().text());
  synthesizer->model->setExactRecurrence(cmd.has("exact"));
  auto take = loadBvhOrReport(*cmd.value("bvh"));
  if (!take) return 2;
  std::optional<FeatureTrack> audio10;
  if (cmd.has("wav")) {
    auto track = extractFeatures(*cmd.value("wav"));
    if (!track) return failUsage(track.error().text());
    audio10 = resampleTrack(*track, int(kModelFps));
  }
  const auto started = std::chrono::steady_clock::now();
  auto result = synthesizeFingers(*synthesizer, take->motion, audio10 ? &*audio10 : nullptr, seed,
                                  *cmd.value("bvh"), cmd.value("roles").value_or(""));
  if (!result) return failUsage(result.error().text());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  if (auto written = writeBvhFile(*cmd.value("out"), *result); !written)
    return failUsage(written.error().text());
  std::cerr << "synthesized " << take->motion.durationSeconds() << " s of fingers with "
            << architectureName(synthesizer->model->spec().architecture) << " in " << seconds
            << " s (" << take->motion.durationSeconds() / seconds << "x real time); wrote "
            << *cmd.value("out") << "\n";
  return 0;
}

} // namespace twh::cli
