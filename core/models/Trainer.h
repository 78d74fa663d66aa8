#pragma once

#include "core/Error.h"
#include "core/models/ModelFile.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace twh {

/// One take to learn from: its BVH and, when it has one, its audio.
struct TrainingTake {
  std::filesystem::path bvh;
  std::optional<std::filesystem::path> wav;
};

/// Where training is, reported after every batch and at the end of every epoch.
struct TrainProgress {
  int epoch = 0; ///< 1-based
  int epochs = 0;
  std::size_t batch = 0; ///< batches done in this epoch
  std::size_t batches = 0;
  double trainLoss = 0.0;       ///< mean over the epoch so far
  double validationLoss = -1.0; ///< after the epoch's validation; -1 before
  double etaSeconds = 0.0;
  bool epochDone = false;
};

struct TrainOptions {
  Architecture architecture = Architecture::Tcn;
  Preset preset = Preset::Small;
  int epochs = 20;
  std::uint64_t seed = 1;
  std::filesystem::path cacheFolder; ///< the feature cache (FeatureCache)
  double validationFraction = 0.2;   ///< of the takes (at least one when there are two)
  std::function<void(const TrainProgress&)> progress;
  std::function<void(const std::string&)> note; ///< skipped takes and the like
};

/// Trains a model with Adam (lr 1e-3) on windows of the takes: features come from the
/// cache (one take group at a time, so the data set need not fit in memory), takes without
/// finger capture are skipped with a note, the takes are split into training and
/// validation by take, the distal axes and normalisations come from the training takes,
/// the VRNN's KL weight warms up linearly over the first half of the epochs, and the
/// parameters of the epoch with the best validation loss are kept. Deterministic for a
/// seed. Refuses an empty set (no take with fingers) and unreadable takes.
Result<FingerSynthesizer> trainFingerModel(const std::vector<TrainingTake>& takes,
                                           const TrainOptions& options);

} // namespace twh
