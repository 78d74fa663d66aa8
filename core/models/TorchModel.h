#pragma once

#include "core/models/FingerModel.h"

#include <memory>
#include <torch/torch.h>

// Shared libtorch machinery of the architectures (included only by the architecture files
// and TorchModel.cpp): parameter views, batches as tensors, the Adam training step.

namespace twh {

/// A FingerModel backed by a torch::nn::Module. Subclasses build the module in their
/// constructor (after seeding torch) and define the loss of a batch.
class TorchFingerModel : public FingerModel {
public:
  std::vector<ParameterView> parameters() override;
  TrainLoss trainStep(const TrainBatch& batch, double klWeight) override;
  TrainLoss evaluate(const TrainBatch& batch, double klWeight) override;
  OptimizerState optimizerState() override;
  std::optional<std::string> restoreOptimizerState(const OptimizerState& state) override;

protected:
  using FingerModel::FingerModel;

  /// The module holding every parameter.
  virtual torch::nn::Module& module() = 0;
  /// Losses of a batch: inputs batch x (history + steps) x inputDim, targets batch x steps
  /// x outputDim. `training` selects random posterior samples (VRNN) over fixed ones.
  virtual std::array<torch::Tensor, 2> losses(const torch::Tensor& inputs,
                                              const torch::Tensor& targets, bool training) = 0;

  /// Inputs of synthesize() as a 1 x frames x inputDim tensor (no copy).
  torch::Tensor takeTensor(std::span<const float> inputs, std::size_t frames) const;
  /// A 1 x frames x outputDim (or frames x outputDim) tensor copied out.
  static std::vector<float> toVector(const torch::Tensor& outputs);

private:
  TrainLoss run(const TrainBatch& batch, double klWeight, bool training);
  torch::optim::Adam& adam();
  std::unique_ptr<torch::optim::Adam> adam_;
};

} // namespace twh
