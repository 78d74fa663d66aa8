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
#include <variant>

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
Result<fs::path> trainingFolder(const std::optional<fs::path>& given,
                                const std::vector<std::string>& files,
                                const std::vector<FingerSynthesizer>& models) {
  if (given) return *given;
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

/// twh eval's usage, description and options.
CommandLine evalCommandLine() {
  return CommandLine(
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
}

/// What a twh eval command line asks for.
struct EvalRequest {
  std::vector<std::string> modelFiles;
  fs::path data;
  std::optional<fs::path> train; ///< --train (default: the models' training folder)
  bool json = false;
  std::uint64_t seed = 1;
  int threads = 0; ///< --threads (0: configureThreads' choice)
};

/// The request of a parsed command line, or what is wrong with it (as the user is told).
Result<EvalRequest> parseEvalRequest(const CommandLine& cmd) {
  for (const char* required : {"model", "data"})
    if (!cmd.has(required))
      return Error{"", 0, std::string("eval needs --") + required + " (see twh eval --help)"};
  EvalRequest request;
  std::string error;
  const auto seed = seedOption(cmd, error);
  if (!seed) return Error{"", 0, error};
  request.seed = *seed;
  const auto threads = threadsOption(cmd, error);
  if (!threads) return Error{"", 0, error};
  request.threads = *threads;
  request.modelFiles = cmd.values("model");
  request.data = *cmd.value("data");
  if (cmd.has("train")) request.train = fs::path(*cmd.value("train"));
  request.json = cmd.has("json");
  return request;
}

/// The models to evaluate, and a row of scores for each (named by its file's stem).
struct Models {
  std::vector<FingerSynthesizer> synthesizers;
  std::vector<Method> methods;
};

Result<Models> loadModels(const std::vector<std::string>& files) {
  Models models;
  for (const std::string& file : files) {
    auto synthesizer = loadModelFile(file);
    if (!synthesizer) return synthesizer.error();
    models.methods.push_back({fs::path(file).stem().string(),
                              architectureName(synthesizer->model->spec().architecture),
                              {}});
    models.synthesizers.push_back(std::move(*synthesizer));
  }
  return models;
}

/// Scores every model and both baselines on one take, against its captured fingers.
class TakeScorer {
public:
  TakeScorer(Models& models, const FingerBaselines& baselines, std::vector<Method>& references,
             std::uint64_t seed)
      : models_(models), baselines_(baselines), references_(references), seed_(seed) {}

  /// Whether the take was scored (false: it has no finger capture, noted); exit status 2
  /// once the error is printed.
  std::variant<bool, int> score(const TakeParticipant& p) {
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
      return false;
    }
    for (std::size_t m = 0; m < models_.methods.size(); ++m) {
      auto synthesized = synthesizeFingers(models_.synthesizers[m], captured,
                                           audio10 ? &*audio10 : nullptr, seed_, file);
      if (!synthesized) return failUsage(synthesized.error().text());
      if (auto added = models_.methods[m].scores.add(*synthesized, captured, *layout, file); !added)
        return failUsage(added.error().text());
    }
    const auto nearestStart = std::chrono::steady_clock::now();
    if (frames.layoutFingerprint != baselines_.layout())
      return failUsage(file + ": its skeleton's joints differ from those of the baselines' "
                              "training takes");
    const std::vector<glm::dquat> nearest = baselines_.nearestNeighbour(frames);
    nearestSeconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - nearestStart).count();
    for (auto [method, rotations] : {std::pair{&references_[0], baselines_.meanPose(frames.frames)},
                                     std::pair{&references_[1], nearest}}) {
      auto written = writeFingerRotations(captured, layout->fingers, rotations, frames.frames);
      if (!written) return failUsage(written.error().text());
      if (auto added = method->scores.add(*written, captured, *layout, file); !added)
        return failUsage(added.error().text());
    }
    return true;
  }

  /// Seconds spent in the nearest-neighbour search so far.
  double nearestSeconds() const { return nearestSeconds_; }

private:
  Models& models_;
  const FingerBaselines& baselines_;
  std::vector<Method>& references_;
  std::uint64_t seed_;
  double nearestSeconds_ = 0.0;
};

void printJson(const std::vector<Method>& models, const std::vector<Method>& baselines,
               std::size_t takes, const FingerBaselines& trained, const fs::path& data,
               const fs::path& train) {
  Json out;
  out["models"] = Json::array();
  for (const Method& m : models)
    out["models"].push_back(scoresJson(m));
  out["baselines"] = Json::array();
  for (const Method& m : baselines)
    out["baselines"].push_back(scoresJson(m));
  out["takes"] = takes;
  out["training_frames"] = trained.frames();
  out["reference_frames"] = trained.referenceFrames();
  out["data"] = fs::absolute(data).lexically_normal().string();
  out["train"] = fs::absolute(train).lexically_normal().string();
  std::cout << out.dump(2) << "\n";
}

/// Evaluates the request's models and the baselines on its takes and prints the scores.
int evaluate(const EvalRequest& request) {
  configureThreads(request.threads);
  auto models = loadModels(request.modelFiles);
  if (!models) return failUsage(models.error().text());
  const fs::path& data = request.data;
  auto participants = participantsIn(data);
  if (!participants) return failUsage(participants.error().text());
  auto train = trainingFolder(request.train, request.modelFiles, models->synthesizers);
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

  TakeScorer scorer(*models, *baselines, references, request.seed);
  std::size_t takes = 0;
  for (const TakeParticipant& p : *participants) {
    const auto scored = scorer.score(p);
    if (const int* status = std::get_if<int>(&scored)) return *status;
    if (std::get<bool>(scored)) ++takes;
  }
  if (takes == 0) return failUsage(data.string() + ": no take with finger capture to evaluate on");
  std::cerr << "evaluated " << models->methods.size() << " models and 2 baselines on " << takes
            << " takes; nearest-neighbour search over " << baselines->referenceFrames() << " of "
            << baselines->frames() << " training frames took " << scorer.nearestSeconds()
            << " s, all "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
            << " s\n";
  if (request.json)
    printJson(models->methods, references, takes, *baselines, data, *train);
  else
    printTable(models->methods, references, takes, data);
  return 0;
}

} // namespace

int runEval(const std::vector<std::string>& args) {
  CommandLine cmd = evalCommandLine();
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  auto request = parseEvalRequest(cmd);
  if (!request) return failUsage(request.error().text());
  return evaluate(*request);
}

} // namespace twh::cli
