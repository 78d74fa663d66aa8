#pragma once

#include "core/models/FingerModel.h"
#include "core/models/Matmul.h"

#include <functional>
#include <memory>
#include <torch/torch.h>

// Shared libtorch machinery of the architectures (included only by the architecture files
// and TorchModel.cpp): parameter views, batches as tensors, the Adam training step.

namespace twh {

/// A take cut into `count` overlapping segments of warmUp + length frames that a recurrent
/// model (LSTM, VRNN) runs side by side as one batch: matrix-matrix products where one frame
/// after another over the whole take is matrix-vector work on every weight. Segment k starts
/// from a zero state at frame k * length; the first keeps all its outputs, every other one
/// discards its first warmUp (its warm-up, covered by the segment before) and keeps the next
/// `length`. Both models are trained on windows of trainSteps frames from a zero state, so
/// with warmUp = trainSteps every kept output has at least the context of a training window.
/// One segment is the sequential recurrence itself.
struct Segments {
  std::int64_t warmUp = 0, length = 0, count = 1;

  /// 1 x frames x d -> count x (warmUp + length) x d, zero past the end of the take.
  torch::Tensor split(const torch::Tensor& take) const;
  /// The kept outputs of split() segments, `frames` x d in take order.
  torch::Tensor join(const torch::Tensor& outputs, std::int64_t frames) const;
};

/// The segments of a take of `frames` frames for a model trained on windows of trainSteps:
/// about 32 of them (more on long takes), each at least trainSteps long; a take too short
/// for 8 is one segment.
Segments segmentsOf(std::int64_t frames, std::int64_t trainSteps);

/// Runs `part(index, first, count)` over rows [0, rows) split into one contiguous part per
/// compute thread (setComputeThreads), each part on a thread of its own whose torch and BLAS
/// operations are single-threaded; returns the number of parts. Recurrent models take
/// thousands of small steps: with every operation split over the threads, each step waits
/// for the slowest of them, so a thread the kernel deschedules (another process on the
/// core) stalls every step. Parts share no step: a descheduled part only delays its own
/// rows. The calling thread's inference and grad modes carry over to the parts; an
/// exception in a part is rethrown once all have ended. One part (one thread, or fewer
/// rows than threads) runs on the calling thread as it is.
std::int64_t inRowParts(
    std::int64_t rows,
    const std::function<void(std::int64_t index, std::int64_t first, std::int64_t count)>& part);
/// inRowParts with a tensor from each part, concatenated along dimension 0.
torch::Tensor
catRowParts(std::int64_t rows,
            const std::function<torch::Tensor(std::int64_t first, std::int64_t count)>& part);

/// A 2-D float tensor as a MatrixRef (no copy; its strides kept).
MatrixRef matrixOf(const torch::Tensor& t);

/// torch::linear (x * weight^T + bias over x's last dimension) with its products by oneDNN
/// (Matmul.h), forward and backward: the same arithmetic, at oneDNN's rate.
torch::Tensor linear(const torch::Tensor& x, const torch::Tensor& weight,
                     const torch::Tensor& bias);
torch::Tensor linear(const torch::Tensor& x, const torch::nn::Linear& layer);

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
  /// x outputDim, `noise` the batch's rows of batchNoise.
  virtual std::array<torch::Tensor, 2>
  losses(const torch::Tensor& inputs, const torch::Tensor& targets, const torch::Tensor& noise) = 0;
  /// The random draws of a batch (batch x frames x d), made before it is cut into parts so
  /// that a step draws the same numbers however it runs; `training` false gives fixed ones.
  /// Undefined (the default) for a model that draws none.
  virtual torch::Tensor batchNoise(std::int64_t batch, std::int64_t frames, bool training);
  /// Whether a training step runs its rows in parts (inRowParts), each part's gradients
  /// summed: for a model whose step is many small operations (VRNN).
  virtual bool trainsInRowParts() const { return false; }

  /// Inputs of synthesize() as a 1 x frames x inputDim tensor (no copy).
  torch::Tensor takeTensor(std::span<const float> inputs, std::size_t frames) const;
  /// A 1 x frames x outputDim (or frames x outputDim) tensor copied out.
  static std::vector<float> toVector(const torch::Tensor& outputs);

private:
  TrainLoss run(const TrainBatch& batch, double klWeight, bool training);
  /// The losses of a training batch with each part's gradients, summed, in the parameters'
  /// grad (total = sum of the parts' losses weighted by their share of the rows).
  std::array<torch::Tensor, 3> lossesInParts(const torch::Tensor& inputs,
                                             const torch::Tensor& targets,
                                             const torch::Tensor& noise, double klWeight,
                                             double lossWeight);
  torch::optim::Adam& adam();
  std::unique_ptr<torch::optim::Adam> adam_;
};

} // namespace twh
