#include "core/models/TorchModel.h"

#include <chrono>
#include <dlfcn.h>

namespace twh {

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
    if (!adam_)
      adam_ = std::make_unique<torch::optim::Adam>(module().parameters(),
                                                   torch::optim::AdamOptions(1e-3));
    adam_->zero_grad();
    total.backward();
    adam_->step();
  }
  return loss;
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
