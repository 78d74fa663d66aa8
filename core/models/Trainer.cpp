#include "core/models/Trainer.h"

#include "core/synthesis/FeatureCache.h"

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <random>

namespace twh {

namespace {

constexpr std::size_t kTakesPerGroup = 16;

/// A take ready for windows: normalised inputs and normalised 136-value targets.
struct PreparedTake {
  std::size_t frames = 0;
  std::vector<float> inputs;
  std::vector<float> targets;
};

struct Window {
  std::size_t take;
  std::size_t start;
};

class Trainer {
public:
  Trainer(const std::vector<TrainingTake>& takes, const TrainOptions& options)
      : takes_(takes), options_(options), cache_(options.cacheFolder),
        spec_(makeModelSpec(options.architecture, options.preset)) {}

  Result<FingerSynthesizer> run();

private:
  Result<TakeFrames> load(std::size_t take) const {
    return cache_.load(takes_[take].bvh, takes_[take].wav);
  }
  Result<PreparedTake> prepare(std::size_t take) const;
  TrainBatch makeBatch(const std::vector<PreparedTake>& prepared,
                       std::span<const Window> windows) const;
  std::vector<Window> windows(const std::vector<PreparedTake>& prepared, std::size_t offset) const;
  Result<double> validate(FingerModel& model);
  void note(const std::string& text) const {
    if (options_.note) options_.note(text);
  }

  const std::vector<TrainingTake>& takes_;
  const TrainOptions& options_;
  FeatureCache cache_;
  ModelSpec spec_;
  std::vector<std::size_t> train_, validation_;
  std::size_t history_ = 0;
  FingerSynthesizer result_;
};

Result<PreparedTake> Trainer::prepare(std::size_t take) const {
  auto frames = load(take);
  if (!frames) return frames.error();
  PreparedTake out;
  out.frames = frames->frames;
  out.targets = encodeOutputs(*frames, result_.axes);
  result_.outputs.normalise(out.targets);
  out.inputs = std::move(frames->inputs);
  result_.inputs.normalise(out.inputs);
  return out;
}

std::vector<Window> Trainer::windows(const std::vector<PreparedTake>& prepared,
                                     std::size_t offset) const {
  const auto steps = std::size_t(spec_.trainSteps);
  std::vector<Window> out;
  for (std::size_t t = 0; t < prepared.size(); ++t)
    for (std::size_t s = std::min(offset, prepared[t].frames); s + steps <= prepared[t].frames;
         s += steps)
      out.push_back({t, s});
  return out;
}

TrainBatch Trainer::makeBatch(const std::vector<PreparedTake>& prepared,
                              std::span<const Window> windows) const {
  TrainBatch batch;
  batch.batch = windows.size();
  batch.steps = std::size_t(spec_.trainSteps);
  batch.history = history_;
  const std::size_t length = batch.history + batch.steps;
  batch.inputs.assign(batch.batch * length * kInputDim, 0.0f);
  batch.targets.resize(batch.batch * batch.steps * kOutputDim);
  for (std::size_t b = 0; b < windows.size(); ++b) {
    const PreparedTake& take = prepared[windows[b].take];
    for (std::size_t i = 0; i < length; ++i) {
      const std::ptrdiff_t frame =
          std::ptrdiff_t(windows[b].start + i) - std::ptrdiff_t(batch.history);
      if (frame < 0) continue; // zero (mean) frames before the take, as at inference
      std::copy_n(take.inputs.data() + std::size_t(frame) * kInputDim, kInputDim,
                  batch.inputs.data() + (b * length + i) * kInputDim);
    }
    std::copy_n(take.targets.data() + windows[b].start * kOutputDim, batch.steps * kOutputDim,
                batch.targets.data() + b * batch.steps * kOutputDim);
  }
  return batch;
}

Result<double> Trainer::validate(FingerModel& model) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t first = 0; first < validation_.size(); first += kTakesPerGroup) {
    std::vector<PreparedTake> prepared;
    for (std::size_t i = first; i < std::min(validation_.size(), first + kTakesPerGroup); ++i) {
      auto take = prepare(validation_[i]);
      if (!take) return take.error();
      prepared.push_back(std::move(*take));
    }
    const std::vector<Window> all = windows(prepared, 0);
    for (std::size_t b = 0; b < all.size(); b += std::size_t(spec_.batchSize)) {
      const std::span<const Window> part(all.data() + b,
                                         std::min(all.size() - b, std::size_t(spec_.batchSize)));
      sum += model.evaluate(makeBatch(prepared, part), 1.0).total * double(part.size());
      count += part.size();
    }
  }
  return count ? sum / double(count) : 0.0;
}

Result<FingerSynthesizer> Trainer::run() {
  const auto started = std::chrono::steady_clock::now();
  // Pass 0: fill the cache, keep the takes that carry fingers.
  std::vector<std::size_t> usable;
  std::size_t frames = 0;
  std::vector<std::size_t> frameCount(takes_.size(), 0);
  for (std::size_t t = 0; t < takes_.size(); ++t) {
    auto take = load(t);
    if (!take) return take.error();
    if (!take->hasFingers) {
      note("skipping " + takes_[t].bvh.filename().string() + ": no finger capture");
      continue;
    }
    if (take->frames < std::size_t(spec_.trainSteps)) {
      note("skipping " + takes_[t].bvh.filename().string() + ": shorter than one training window");
      continue;
    }
    frameCount[t] = take->frames;
    usable.push_back(t);
  }
  if (usable.empty()) return Error{"", 0, "no take with finger capture to train on"};
  std::mt19937_64 random(options_.seed);
  std::shuffle(usable.begin(), usable.end(), random);
  std::size_t validationCount = 0;
  if (usable.size() >= 2)
    validationCount =
        std::clamp(std::size_t(std::lround(options_.validationFraction * double(usable.size()))),
                   std::size_t(1), usable.size() - 1);
  validation_.assign(usable.begin(), usable.begin() + std::ptrdiff_t(validationCount));
  train_.assign(usable.begin() + std::ptrdiff_t(validationCount), usable.end());
  std::sort(train_.begin(), train_.end());
  if (validation_.empty()) {
    note("only one take with fingers: validating on the training take");
    validation_ = train_;
  }
  for (std::size_t t : train_)
    frames += frameCount[t];

  // Passes 1 and 2: distal axes, then normalisations, over the training takes.
  DistalAxisEstimator estimator;
  for (std::size_t t : train_) {
    auto take = load(t);
    if (!take) return take.error();
    estimator.add(*take);
  }
  result_.axes = estimator.axes();
  NormalisationBuilder inputStats(kInputDim), outputStats(kOutputDim);
  for (std::size_t t : train_) {
    auto take = load(t);
    if (!take) return take.error();
    inputStats.add(take->inputs);
    outputStats.add(encodeOutputs(*take, result_.axes));
  }
  result_.inputs = inputStats.build();
  result_.outputs = outputStats.build();

  result_.model = createFingerModel(spec_, options_.seed);
  FingerModel& model = *result_.model;
  history_ = model.historyFrames();
  const auto steps = std::size_t(spec_.trainSteps), batchSize = std::size_t(spec_.batchSize);
  std::size_t batchesPerEpoch = 0;
  for (std::size_t t : train_)
    batchesPerEpoch += frameCount[t] / steps;
  batchesPerEpoch = std::max<std::size_t>(1, (batchesPerEpoch + batchSize - 1) / batchSize);

  nlohmann::ordered_json trainLosses = nlohmann::ordered_json::array(),
                         validationLosses = nlohmann::ordered_json::array(),
                         trainMse = nlohmann::ordered_json::array();
  double best = std::numeric_limits<double>::infinity();
  int bestEpoch = 0;
  std::vector<std::vector<float>> bestParameters;
  std::size_t batchesDone = 0;
  const std::size_t batchesTotal = batchesPerEpoch * std::size_t(options_.epochs);
  const int warmupEpochs = std::max(1, options_.epochs / 2);
  for (int epoch = 1; epoch <= options_.epochs; ++epoch) {
    std::vector<std::size_t> order = train_;
    std::shuffle(order.begin(), order.end(), random);
    double lossSum = 0.0, mseSum = 0.0;
    std::size_t lossCount = 0, batch = 0;
    for (std::size_t first = 0; first < order.size(); first += kTakesPerGroup) {
      std::vector<PreparedTake> prepared;
      for (std::size_t i = first; i < std::min(order.size(), first + kTakesPerGroup); ++i) {
        auto take = prepare(order[i]);
        if (!take) return take.error();
        prepared.push_back(std::move(*take));
      }
      std::vector<Window> all =
          windows(prepared, std::uniform_int_distribution<std::size_t>(0, steps - 1)(random));
      std::shuffle(all.begin(), all.end(), random);
      for (std::size_t b = 0; b < all.size(); b += batchSize) {
        const std::span<const Window> part(all.data() + b, std::min(all.size() - b, batchSize));
        const double progress =
            (double(epoch - 1) + double(batch) / double(batchesPerEpoch)) / double(warmupEpochs);
        const double klWeight =
            spec_.architecture == Architecture::Vrnn ? std::min(1.0, progress) : 0.0;
        const TrainLoss loss = model.trainStep(makeBatch(prepared, part), klWeight);
        lossSum += loss.total;
        mseSum += loss.mse;
        ++lossCount, ++batch, ++batchesDone;
        if (options_.progress) {
          const double elapsed =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
          options_.progress({epoch, options_.epochs, batch, batchesPerEpoch,
                             lossSum / double(lossCount), -1.0,
                             elapsed / double(batchesDone) *
                                 double(batchesTotal - std::min(batchesTotal, batchesDone)),
                             false});
        }
      }
    }
    auto validation = validate(model);
    if (!validation) return validation.error();
    trainLosses.push_back(lossSum / double(std::max<std::size_t>(1, lossCount)));
    trainMse.push_back(mseSum / double(std::max<std::size_t>(1, lossCount)));
    validationLosses.push_back(*validation);
    if (*validation < best) {
      best = *validation;
      bestEpoch = epoch;
      bestParameters.clear();
      for (const ParameterView& p : model.parameters())
        bestParameters.emplace_back(p.data, p.data + p.count);
    }
    if (options_.progress) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      options_.progress({epoch, options_.epochs, batch, batchesPerEpoch,
                         trainLosses.back().get<double>(), *validation,
                         elapsed / double(batchesDone) *
                             double(batchesTotal - std::min(batchesTotal, batchesDone)),
                         true});
    }
  }
  if (!bestParameters.empty()) {
    auto params = model.parameters();
    for (std::size_t i = 0; i < params.size(); ++i)
      std::copy(bestParameters[i].begin(), bestParameters[i].end(), params[i].data);
  }
  nlohmann::ordered_json summary;
  summary["takes_train"] = train_.size();
  summary["takes_validation"] = validationCount;
  summary["frames_train"] = frames;
  summary["epochs"] = options_.epochs;
  summary["seed"] = options_.seed;
  summary["batch_size"] = spec_.batchSize;
  summary["window_frames"] = spec_.trainSteps;
  summary["best_epoch"] = bestEpoch;
  summary["best_validation_loss"] = best;
  summary["train_loss"] = trainLosses;
  summary["train_mse"] = trainMse;
  summary["validation_loss"] = validationLosses;
  summary["seconds"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  result_.trainingJson = summary.dump();
  return std::move(result_);
}

} // namespace

Result<FingerSynthesizer> trainFingerModel(const std::vector<TrainingTake>& takes,
                                           const TrainOptions& options) {
  if (options.epochs < 1) return Error{"", 0, "epochs must be at least 1"};
  Trainer trainer(takes, options);
  return trainer.run();
}

} // namespace twh
