#pragma once

// What a training checkpoint holds besides the checkpoint file's framing (CheckpointFile.h):
// where training stands, the model's parameters and optimiser state, the best parameters
// so far, and what the run must agree on to resume it. Used by Trainer.cpp only.

#include "core/Error.h"
#include "core/models/FingerModel.h"

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

namespace twh {

/// Where training stands: everything a checkpoint holds besides tensors.
struct TrainingPosition {
  using Json = nlohmann::ordered_json;
  int epoch = 1;           ///< the epoch in progress (or next to start)
  std::size_t batch = 0;   ///< batches of it done
  std::size_t steps = 0;   ///< optimiser steps since the start
  std::string epochRandom; ///< the shuffling generator at the start of `epoch`
  double lossSum = 0.0, mseSum = 0.0;
  std::size_t lossCount = 0;
  Json trainLosses = Json::array(), trainMse = Json::array(), validationLosses = Json::array();
  double best = std::numeric_limits<double>::infinity();
  int bestEpoch = 0;
  int warmupEpochs = 1;
  double seconds = 0.0; ///< of training before this run (when saved: up to the save)
};

/// What a checkpoint must have been made with to be resumed: the run's options (every key
/// must match) and its data (take lists with frame counts, and the normalisation's hash).
struct CheckpointIdentity {
  nlohmann::ordered_json options;
  nlohmann::ordered_json data;
};

/// The generator's state as text (what TrainingPosition::epochRandom holds).
std::string randomText(const std::mt19937_64& random);

/// Writes the checkpoint atomically.
Result<Done> saveTrainingCheckpoint(const std::filesystem::path& file,
                                    const CheckpointIdentity& identity,
                                    const TrainingPosition& position, FingerModel& model,
                                    const std::vector<std::vector<float>>& bestParameters);

/// Reads a checkpoint into `position`, the model, `random` (the shuffling generator at
/// the start of the epoch in progress) and `bestParameters`, after checking it was made by
/// a run with the same identity and no more than `epochs` epochs done; the error names the
/// file and the first thing that differs.
Result<Done> resumeTrainingCheckpoint(const std::filesystem::path& file,
                                      const CheckpointIdentity& identity, int epochs,
                                      TrainingPosition& position, std::mt19937_64& random,
                                      FingerModel& model,
                                      std::vector<std::vector<float>>& bestParameters);

} // namespace twh
