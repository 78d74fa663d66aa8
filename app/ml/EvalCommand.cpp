#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/features/ExtractFeatures.h"
#include "core/models/Synthesize.h"
#include "core/synthesis/FeatureCache.h"
#include "core/synthesis/FingerBaselines.h"
#include "core/synthesis/FingerMetrics.h"
#include "core/synthesis/FingerWriter.h"
#include "core/takes/TakeScanner.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace twh::cli {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// One row of the evaluation: a model or a baseline and its accumulated scores.
struct Method {
  std::string name;
  std::string arch;
  FingerScoreAccumulator scores;
};

/// Participants of the takes in `folder` that may carry fingers (metadata does not exclude
/// them); the caller checks each one's capture.
Result<std::vector<TakeParticipant>> participantsIn(const fs::path& folder) {
  auto scan = scanTakes(folder);
  if (!scan) return scan.error();
  std::vector<TakeParticipant> out;
  for (const Take& take : scan->takes)
    for (const TakeParticipant& p : take.participants)
      if (p.fingers != FingerCapture::Excluded) out.push_back(p);
  return out;
}

/// The folder the baselines learn from: --train, else the one every model's training
/// summary records.
Result<fs::path> trainingFolder(const CommandLine& cmd, const std::vector<std::string>& files,
                                const std::vector<FingerSynthesizer>& models) {
  if (cmd.has("train")) return fs::path(*cmd.value("train"));
  std::optional<std::string> folder;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const Json summary = Json::parse(models[i].trainingJson, nullptr, false);
    const std::string data = summary.is_object() ? summary.value("data", "") : "";
    if (data.empty())
      return Error{files[i], 0, "records no training folder for the baselines: give --train DIR"};
    if (folder && *folder != data)
      return Error{"", 0,
                   "the models were trained on different folders (" + *folder + ", " + data +
                       "): give --train DIR for the baselines"};
    folder = data;
  }
  if (!fs::is_directory(*folder))
    return Error{"", 0,
                 "the models were trained on " + *folder +
                     ", which is not a folder here (any more): give --train DIR with the "
                     "takes they were trained on, for the baselines"};
  return fs::path(*folder);
}

Result<FingerBaselines> loadBaselines(const fs::path& folder) {
  auto participants = participantsIn(folder);
  if (!participants) return participants.error();
  const FeatureCache cache(folder / ".twh-cache");
  FingerBaselines baselines;
  for (const TakeParticipant& p : *participants) {
    auto frames = cache.load(p.bvh, p.wav);
    if (!frames) frames = loadTakeFrames(p.bvh, p.wav); // e.g. a read-only training folder
    if (!frames) return frames.error();
    if (auto added = baselines.add(*frames); !added)
      return Error{p.bvh.string(), 0, added.error().message};
  }
  if (baselines.frames() == 0)
    return Error{folder.string(), 0, "no take with finger capture to build the baselines from"};
  baselines.finish();
  return baselines;
}

Json scoresJson(const Method& method) {
  const FingerScores s = method.scores.scores();
  return {{"name", method.name},
          {"arch", method.arch},
          {"angle_error_deg", s.angleErrorDegrees},
          {"tip_error_cm", s.tipErrorCm},
          {"jerk", s.jerk},
          {"hellinger", s.hellinger},
          {"captured_jerk", s.capturedJerk},
          {"frames", s.frames}};
}

void printTable(const std::vector<Method>& models, const std::vector<Method>& baselines,
                std::size_t takes, const fs::path& data) {
  const FingerScores first = (models.empty() ? baselines : models).front().scores.scores();
  std::printf("fingers of %zu takes in %s (%zu frames) against the capture\n\n", takes,
              data.string().c_str(), first.frames);
  std::printf("%-20s %-9s %10s %9s %13s %10s\n", "method", "arch", "angle deg", "tip cm",
              "jerk m/s^3", "hellinger");
  for (const auto* group : {&models, &baselines})
    for (const Method& m : *group) {
      const FingerScores s = m.scores.scores();
      std::printf("%-20s %-9s %10.2f %9.3f %13.1f %10.3f\n", m.name.c_str(), m.arch.c_str(),
                  s.angleErrorDegrees, s.tipErrorCm, s.jerk, s.hellinger);
    }
  std::printf("%-20s %-9s %10.2f %9.3f %13.1f %10.3f\n", "(captured)", "-", 0.0, 0.0,
              first.capturedJerk, 0.0);
  std::printf(
      "\nangle: geodesic angle between local rotations, mean over frames and the 32 finger\n"
      "joints. tip: distance of the 10 fingertips (FK to the End Sites) in the wrist frame.\n"
      "jerk: mean |third difference| * fps^3 of the fingertips in the wrist frame at the\n"
      "take's rate. hellinger: between fingertip speed histograms (%zu bins of %.0f cm/s).\n",
      kSpeedBins, kSpeedBinWidth);
}

} // namespace

int runEval(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh eval --model FILE [--model FILE ...] --data DIR [--train DIR] [--json] [--seed N]\n"
      "         [--threads N]",
      "Compares each model's synthesized fingers with the capture on every take of DIR that\n"
      "has finger capture, next to two baselines built from the training takes: the mean\n"
      "pose, and the nearest neighbour (the fingers of the training frame whose normalised\n"
      "model inputs are closest; exact search over the training frames, or over a seeded\n"
      "uniform sample of 250,000 of them when there are more). Figures: joint-angle error "
      "(degrees),\n"
      "fingertip error in the wrist frame (cm), fingertip jerk (m/s^3; the capture's too)\n"
      "and the Hellinger distance of fingertip speed histograms. The training takes are the\n"
      "folder the models' training summary records, or --train.",
      {{"model", "FILE", "trained model (.twhm); repeat for several", true},
       {"data", "DIR", "folder of takes to evaluate on (BVH + WAV)"},
       {"train", "DIR", "training takes of the baselines (default: the models' training folder)"},
       {"json", "", "print JSON instead of a table"},
       {"seed", "N", "VRNN sampling seed (default 1)"},
       {"threads", "N", "compute threads, 1 to 64 (default 2)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  for (const char* required : {"model", "data"})
    if (!cmd.has(required))
      return failUsage(std::string("eval needs --") + required + " (see twh eval --help)");
  std::string error;
  const auto seedOrNone = seedOption(cmd, error);
  if (!seedOrNone) return failUsage(error);
  const std::uint64_t seed = *seedOrNone;
  const auto threads = threadsOption(cmd, error);
  if (!threads) return failUsage(error);
  configureThreads(*threads);

  const std::vector<std::string> files = cmd.values("model");
  std::vector<FingerSynthesizer> synthesizers;
  std::vector<Method> models;
  for (const std::string& file : files) {
    auto synthesizer = loadModelFile(file);
    if (!synthesizer) return failUsage(synthesizer.error().text());
    models.push_back({fs::path(file).stem().string(),
                      architectureName(synthesizer->model->spec().architecture),
                      {}});
    synthesizers.push_back(std::move(*synthesizer));
  }
  const fs::path data = *cmd.value("data");
  auto participants = participantsIn(data);
  if (!participants) return failUsage(participants.error().text());
  auto train = trainingFolder(cmd, files, synthesizers);
  if (!train) return failUsage(train.error().text());
  std::error_code same;
  if (fs::equivalent(*train, data, same))
    std::cerr << "note: " << data.string()
              << " is also the baselines' training folder: the nearest neighbour finds the "
                 "captured frames themselves\n";
  const auto started = std::chrono::steady_clock::now();
  auto baselines = loadBaselines(*train);
  if (!baselines) return failUsage(baselines.error().text());
  std::vector<Method> references{{"mean_pose", "baseline", {}},
                                 {"nearest_neighbour", "baseline", {}}};

  std::size_t takes = 0;
  double nearestSeconds = 0.0;
  for (const TakeParticipant& p : *participants) {
    const std::string file = p.bvh.string();
    auto bvh = loadBvhOrReport(file);
    if (!bvh) return 2;
    const Motion& captured = bvh->motion;
    std::optional<FeatureTrack> audio10;
    if (p.wav) {
      auto track = extractFeatures(*p.wav);
      if (!track) return failUsage(track.error().text());
      audio10 = resampleTrack(*track, int(kModelFps));
    }
    auto layout = loadSynthesisLayout(captured.skeleton, file);
    if (!layout) return failUsage(layout.error().text());
    const auto frames = extractTakeFrames(captured, *layout, audio10 ? &*audio10 : nullptr);
    if (!frames.hasFingers) {
      std::cerr << "note: skipping " << p.bvh.filename().string() << ": no finger capture\n";
      continue;
    }
    for (std::size_t m = 0; m < models.size(); ++m) {
      auto synthesized =
          synthesizeFingers(synthesizers[m], captured, audio10 ? &*audio10 : nullptr, seed, file);
      if (!synthesized) return failUsage(synthesized.error().text());
      if (auto added = models[m].scores.add(*synthesized, captured, *layout, file); !added)
        return failUsage(added.error().text());
    }
    const auto nearestStart = std::chrono::steady_clock::now();
    if (frames.layoutFingerprint != baselines->layout())
      return failUsage(file + ": its skeleton's joints differ from those of the baselines' "
                              "training takes");
    const std::vector<glm::dquat> nearest = baselines->nearestNeighbour(frames);
    nearestSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - nearestStart).count();
    for (auto [method, rotations] : {std::pair{&references[0], baselines->meanPose(frames.frames)},
                                     std::pair{&references[1], nearest}}) {
      auto written = writeFingerRotations(captured, layout->fingers, rotations, frames.frames);
      if (!written) return failUsage(written.error().text());
      if (auto added = method->scores.add(*written, captured, *layout, file); !added)
        return failUsage(added.error().text());
    }
    ++takes;
  }
  if (takes == 0) return failUsage(data.string() + ": no take with finger capture to evaluate on");
  std::cerr << "evaluated " << models.size() << " models and 2 baselines on " << takes
            << " takes; nearest-neighbour search over " << baselines->referenceFrames() << " of "
            << baselines->frames() << " training frames took " << nearestSeconds << " s, all "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
            << " s\n";
  if (cmd.has("json")) {
    Json out;
    out["models"] = Json::array();
    for (const Method& m : models)
      out["models"].push_back(scoresJson(m));
    out["baselines"] = Json::array();
    for (const Method& m : references)
      out["baselines"].push_back(scoresJson(m));
    out["takes"] = takes;
    out["training_frames"] = baselines->frames();
    out["reference_frames"] = baselines->referenceFrames();
    out["data"] = fs::absolute(data).lexically_normal().string();
    out["train"] = fs::absolute(*train).lexically_normal().string();
    std::cout << out.dump(2) << "\n";
  } else {
    printTable(models, references, takes, data);
  }
  return 0;
}

} // namespace twh::cli
