#pragma once

#include "core/models/ModelSpec.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

// The torch-free interface to the finger-synthesis models. Everything else in the project
// talks to models through this header; only the architecture files include libtorch.

namespace twh {

struct FingertipLoss; // FingertipLoss.h

/// One named parameter tensor of a model: its shape and its contiguous float storage,
/// owned by the model (valid while the model lives; writing to it changes the model).
struct ParameterView {
  std::string name;
  std::vector<std::int64_t> shape;
  float* data = nullptr;
  std::size_t count = 0;
};

/// A training batch of normalised frames: `batch` windows, each of history + steps input
/// frames (history = FingerModel::historyFrames(); zero frames before a take's start) and
/// `steps` target frames aligned with the last `steps` inputs. Row-major.
struct TrainBatch {
  std::size_t batch = 0;
  std::size_t steps = 0;
  std::size_t history = 0;
  std::vector<float> inputs;  ///< batch * (history + steps) * inputDim
  std::vector<float> targets; ///< batch * steps * outputDim
  /// Multiplies the loss before the backward pass: a process's share of a global batch
  /// in data-parallel training (1 otherwise). The returned losses are not multiplied.
  double lossWeight = 1.0;
};

/// Adam's state of one parameter (in parameters() order): steps taken and both moments.
struct AdamMoments {
  std::int64_t step = 0;
  std::vector<float> expAvg;
  std::vector<float> expAvgSq;
};

/// What training needs beyond the parameters to continue exactly where it stopped:
/// Adam's state (empty before the first step) and libtorch's CPU random generator
/// (the VRNN's training noise), as the generator's opaque bytes.
struct OptimizerState {
  std::vector<AdamMoments> adam;
  std::string random;
};

/// Called by trainStep between the backward pass and Adam's step with a view of every
/// gradient (parameters() order); data-parallel training sums them over processes.
using GradientHook = std::function<void(const std::vector<ParameterView>& gradients)>;

/// Losses of one batch: mse of the outputs (normalised units), kl the VRNN's KL term per
/// output value (0 for the others), total what is minimised: mse + klWeight * kl.
struct TrainLoss {
  double total = 0.0;
  double mse = 0.0;
  double kl = 0.0;
};

/// A finger-synthesis network. Inputs and outputs are normalised model frames
/// (SynthesisLayout.h); the model knows nothing of skeletons or files.
class FingerModel {
public:
  virtual ~FingerModel() = default;

  const ModelSpec& spec() const { return spec_; }
  /// Input frames before the first target that a window needs (TCN: 99; others 0).
  virtual std::size_t historyFrames() const = 0;
  /// Every parameter tensor in a fixed order with unique names.
  virtual std::vector<ParameterView> parameters() = 0;
  std::size_t parameterCount();

  /// Outputs for a whole take: `frames` rows of inputDim in, frames rows of outputDim
  /// out, in one pass (TCN over the whole take; LSTM and VRNN over overlapping segments, see
  /// setExactRecurrence; the VRNN samples its latent from the prior with a generator seeded
  /// by `seed`: same seed, same outputs).
  virtual std::vector<float> synthesize(std::span<const float> inputs, std::size_t frames,
                                        std::uint64_t seed) = 0;
  /// With true, a recurrent model (LSTM, VRNN) runs frame after frame over the whole take
  /// (exact and slow) instead of as overlapping segments in one batch (the default,
  /// Segments in TorchModel.h); the TCN ignores it.
  void setExactRecurrence(bool exact) { exactRecurrence_ = exact; }

  /// One Adam step (learning rate 1e-3) on a batch; returns the losses before the step.
  virtual TrainLoss trainStep(const TrainBatch& batch, double klWeight) = 0;
  /// The losses of a batch without training (VRNN: z at the posterior mean).
  virtual TrainLoss evaluate(const TrainBatch& batch, double klWeight) = 0;

  /// A copy of Adam's state and the training random generator, for checkpoints.
  virtual OptimizerState optimizerState() = 0;
  /// Restores what optimizerState() returned; refuses (with the reason) moments whose
  /// count or sizes differ from this model's parameters.
  virtual std::optional<std::string> restoreOptimizerState(const OptimizerState& state) = 0;
  /// Installs (or with an empty function removes) the hook trainStep calls on gradients.
  void setGradientHook(GradientHook hook) { gradientHook_ = std::move(hook); }
  /// Adds the fingertip-position loss to every later training and validation loss (its
  /// term is included in TrainLoss::mse and total). Only the TCN has it: the others
  /// refuse, with the reason.
  virtual std::optional<std::string> useFingertipLoss(const FingertipLoss& loss);

protected:
  explicit FingerModel(ModelSpec spec) : spec_(spec) {}
  const GradientHook& gradientHook() const { return gradientHook_; }
  bool exactRecurrence() const { return exactRecurrence_; }

private:
  ModelSpec spec_;
  GradientHook gradientHook_;
  bool exactRecurrence_ = false;
};

/// A freshly initialised model of `spec`; the weights depend only on spec and seed.
std::unique_ptr<FingerModel> createFingerModel(const ModelSpec& spec, std::uint64_t seed);

/// Sets libtorch's intra-op threads and OpenBLAS's threads (when OpenBLAS is the BLAS) to
/// `threads` (>= 1). OMP_WAIT_POLICY=PASSIVE must be in the environment before the process
/// starts for two threads not to spin against OpenBLAS (docs/reference/build-stack.md);
/// twh-ml sees to it.
void setComputeThreads(int threads);

/// The machine's measured single-precision matrix-multiply rate in GFLOP/s: the best of
/// `repeats` products of two n x n matrices through libtorch (the BLAS the models use).
double measureMatmulGflops(int n, int repeats);

} // namespace twh
