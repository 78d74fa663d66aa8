#include "core/models/TorchModel.h"

#include <ATen/CPUGeneratorImpl.h>
#include <chrono>
#include <cstring>
#include <dlfcn.h>

namespace twh {

torch::Tensor Segments::split(const torch::Tensor& take) const {
  const std::int64_t padded = count * length + warmUp;
  const torch::Tensor whole =
      torch::constant_pad_nd(take, {0, 0, 0, padded - take.size(1)}).squeeze(0);
  return whole.unfold(0, warmUp + length, length).transpose(1, 2).contiguous();
}

torch::Tensor Segments::join(const torch::Tensor& outputs, std::int64_t frames) const {
  const torch::Tensor kept =
      torch::cat({outputs[0].narrow(0, 0, warmUp),
                  outputs.narrow(1, warmUp, length).reshape({count * length, outputs.size(2)})});
  return kept.narrow(0, 0, frames);
}

namespace {
/// Rows of a segment batch: matrix products with this many rows run near the machine's
/// multiply rate, so more segments would only add warm-up frames.
constexpr std::int64_t kSegmentRows = 32;
/// Fewest segments worth a batch: a matrix product packs every weight on every step, which
/// costs about three matrix-vector passes, so fewer rows save too few steps.
constexpr std::int64_t kMinSegments = 8;
} // namespace

Segments segmentsOf(std::int64_t frames, std::int64_t trainSteps) {
  Segments s;
  s.warmUp = trainSteps;
  s.length = std::max(trainSteps, (frames - trainSteps + kSegmentRows - 1) / kSegmentRows);
  s.count = (frames - s.warmUp + s.length - 1) / s.length;
  if (s.count < kMinSegments) return {0, std::max<std::int64_t>(frames, 1), 1};
  return s;
}

std::vector<ParameterView> TorchFingerModel::parameters() {
  std::vector<ParameterView> out;
  for (auto& item : module().named_parameters(true)) {
    torch::Tensor& t = item.value();
    ParameterView view;
    view.name = item.key();
    view.shape.assign(t.sizes().begin(), t.sizes().end());
    view.data = t.data_ptr<float>();
    view.count = std::size_t(t.numel());
    out.push_back(std::move(view));
  }
  return out;
}

torch::Tensor TorchFingerModel::takeTensor(std::span<const float> inputs,
                                           std::size_t frames) const {
  return torch::from_blob(const_cast<float*>(inputs.data()),
                          {1, std::int64_t(frames), spec().inputDim});
}

std::vector<float> TorchFingerModel::toVector(const torch::Tensor& outputs) {
  const torch::Tensor c = outputs.contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

TrainLoss TorchFingerModel::run(const TrainBatch& batch, double klWeight, bool training) {
  const auto b = std::int64_t(batch.batch);
  const torch::Tensor inputs =
      torch::from_blob(const_cast<float*>(batch.inputs.data()),
                       {b, std::int64_t(batch.history + batch.steps), spec().inputDim});
  const torch::Tensor targets = torch::from_blob(const_cast<float*>(batch.targets.data()),
                                                 {b, std::int64_t(batch.steps), spec().outputDim});
  module().train(training);
  std::optional<torch::NoGradGuard> noGrad;
  if (!training) noGrad.emplace();
  auto [mse, kl] = losses(inputs, targets, training);
  torch::Tensor total = mse + klWeight * kl;
  TrainLoss loss{total.item<double>(), mse.item<double>(), kl.item<double>()};
  if (training) {
    adam().zero_grad();
    (batch.lossWeight == 1.0 ? total : total * batch.lossWeight).backward();
    if (gradientHook()) {
      std::vector<ParameterView> gradients;
      for (auto& item : module().named_parameters(true)) {
        torch::Tensor& grad = item.value().mutable_grad();
        if (!grad.defined()) grad = torch::zeros_like(item.value());
        gradients.push_back({item.key(),
                             {grad.sizes().begin(), grad.sizes().end()},
                             grad.data_ptr<float>(),
                             std::size_t(grad.numel())});
      }
      gradientHook()(gradients);
    }
    adam().step();
  }
  return loss;
}

torch::optim::Adam& TorchFingerModel::adam() {
  if (!adam_)
    adam_ = std::make_unique<torch::optim::Adam>(module().parameters(),
                                                 torch::optim::AdamOptions(1e-3));
  return *adam_;
}

namespace {

std::vector<float> copyOut(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

} // namespace

OptimizerState TorchFingerModel::optimizerState() {
  OptimizerState out;
  at::Generator generator = at::detail::getDefaultCPUGenerator();
  std::unique_lock<std::mutex> lock(generator.mutex());
  const torch::Tensor bytes = generator.get_state();
  lock.unlock();
  out.random.assign(reinterpret_cast<const char*>(bytes.data_ptr<std::uint8_t>()),
                    std::size_t(bytes.numel()));
  if (!adam_) return out;
  for (const torch::Tensor& p : module().parameters()) {
    const auto found = adam_->state().find(c10::guts::to_string(p.unsafeGetTensorImpl()));
    if (found == adam_->state().end()) return OptimizerState{{}, out.random};
    const auto& s = static_cast<const torch::optim::AdamParamState&>(*found->second);
    out.adam.push_back({s.step(), copyOut(s.exp_avg()), copyOut(s.exp_avg_sq())});
  }
  return out;
}

std::optional<std::string> TorchFingerModel::restoreOptimizerState(const OptimizerState& state) {
  const std::vector<torch::Tensor> params = module().parameters();
  if (!state.adam.empty() && state.adam.size() != params.size())
    return "Adam state for " + std::to_string(state.adam.size()) + " parameters, the model has " +
           std::to_string(params.size());
  for (std::size_t i = 0; i < state.adam.size(); ++i)
    if (state.adam[i].expAvg.size() != std::size_t(params[i].numel()) ||
        state.adam[i].expAvgSq.size() != std::size_t(params[i].numel()) || state.adam[i].step < 1)
      return "Adam state of parameter " + std::to_string(i) + " does not fit its tensor";
  torch::Tensor bytes = torch::empty({std::int64_t(state.random.size())}, torch::kUInt8);
  std::memcpy(bytes.data_ptr<std::uint8_t>(), state.random.data(), state.random.size());
  try {
    at::Generator generator = at::detail::getDefaultCPUGenerator();
    std::lock_guard<std::mutex> lock(generator.mutex());
    generator.set_state(bytes);
  } catch (const c10::Error&) {
    return "the random generator state is not libtorch's CPU generator state";
  }
  adam_.reset();
  for (std::size_t i = 0; i < state.adam.size(); ++i) {
    auto moments = std::make_unique<torch::optim::AdamParamState>();
    moments->step(state.adam[i].step);
    moments->exp_avg(
        torch::from_blob(const_cast<float*>(state.adam[i].expAvg.data()), params[i].sizes())
            .clone());
    moments->exp_avg_sq(
        torch::from_blob(const_cast<float*>(state.adam[i].expAvgSq.data()), params[i].sizes())
            .clone());
    adam().state()[c10::guts::to_string(params[i].unsafeGetTensorImpl())] = std::move(moments);
  }
  return std::nullopt;
}

TrainLoss TorchFingerModel::trainStep(const TrainBatch& batch, double klWeight) {
  return run(batch, klWeight, true);
}
TrainLoss TorchFingerModel::evaluate(const TrainBatch& batch, double klWeight) {
  return run(batch, klWeight, false);
}

void setComputeThreads(int threads) {
  torch::set_num_threads(std::max(1, threads));
  // OpenBLAS starts its own threads, which torch::set_num_threads does not control.
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(std::max(1, threads));
}

double measureMatmulGflops(int n, int repeats) {
  c10::InferenceMode guard;
  const torch::Tensor a = torch::rand({n, n}), b = torch::rand({n, n});
  torch::Tensor c = torch::mm(a, b);
  double best = 0.0;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    c = torch::mm(a, b);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::max(best, 2.0 * double(n) * n * n / seconds / 1e9);
  }
  return best;
}

} // namespace twh
