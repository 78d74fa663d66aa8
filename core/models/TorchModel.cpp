#include "core/models/TorchModel.h"

#include <ATen/CPUGeneratorImpl.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <dlfcn.h>
#include <exception>
#include <thread>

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

MatrixRef matrixOf(const torch::Tensor& t) {
  return {t.data_ptr<float>(), t.size(0), t.size(1), t.stride(0), t.stride(1)};
}

namespace {

/// torch::linear on rows (x: rows x in) with oneDNN products; the bias gradient is the sum
/// of the output gradient's rows, and x's gradient is left out when x needs none (a network's
/// input).
struct OnednnLinear : torch::autograd::Function<OnednnLinear> {
  static torch::Tensor forward(torch::autograd::AutogradContext* context, const torch::Tensor& x,
                               const torch::Tensor& weight, const torch::Tensor& bias) {
    const torch::Tensor rows = x.contiguous(), w = weight.contiguous(), b = bias.contiguous();
    const torch::Tensor out = torch::empty({rows.size(0), w.size(0)});
    multiply(matrixOf(rows), matrixOf(w).transposed(), matrixOf(out), false, b.data_ptr<float>());
    context->save_for_backward({rows, w});
    return out;
  }

  static torch::autograd::variable_list backward(torch::autograd::AutogradContext* context,
                                                 torch::autograd::variable_list gradients) {
    const torch::autograd::variable_list saved = context->get_saved_variables();
    const torch::Tensor &rows = saved[0], &w = saved[1];
    const torch::Tensor gradOut = gradients[0].contiguous();
    torch::Tensor gradRows;
    if (context->needs_input_grad(0)) {
      gradRows = torch::empty_like(rows);
      multiply(matrixOf(gradOut), matrixOf(w), matrixOf(gradRows));
    }
    const torch::Tensor gradWeight = torch::empty_like(w);
    multiply(matrixOf(gradOut).transposed(), matrixOf(rows), matrixOf(gradWeight));
    return {gradRows, gradWeight, gradOut.sum(0)};
  }
};

} // namespace

torch::Tensor linear(const torch::Tensor& x, const torch::Tensor& weight,
                     const torch::Tensor& bias) {
  std::vector<std::int64_t> shape(x.sizes().begin(), x.sizes().end());
  shape.back() = weight.size(0);
  return OnednnLinear::apply(x.reshape({-1, x.size(-1)}), weight, bias).view(shape);
}

torch::Tensor linear(const torch::Tensor& x, const torch::nn::Linear& layer) {
  return linear(x, layer->weight, layer->bias);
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
  const torch::Tensor noise = batchNoise(b, inputs.size(1), training);
  if (training) adam().zero_grad();
  torch::Tensor total, mse, kl;
  if (training && trainsInRowParts()) {
    std::tie(total, mse, kl) =
        std::tuple_cat(lossesInParts(inputs, targets, noise, klWeight, batch.lossWeight));
  } else {
    std::tie(mse, kl) = std::tuple_cat(losses(inputs, targets, noise));
    total = mse + klWeight * kl;
    if (training) (batch.lossWeight == 1.0 ? total : total * batch.lossWeight).backward();
  }
  TrainLoss loss{total.item<double>(), mse.item<double>(), kl.item<double>()};
  if (training) {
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

std::array<torch::Tensor, 3> TorchFingerModel::lossesInParts(const torch::Tensor& inputs,
                                                             const torch::Tensor& targets,
                                                             const torch::Tensor& noise,
                                                             double klWeight, double lossWeight) {
  const std::int64_t rows = inputs.size(0);
  const std::vector<torch::Tensor> params = module().parameters();
  struct Part {
    torch::Tensor total, mse, kl;
    std::vector<torch::Tensor> gradients;
  };
  std::vector<Part> parts(std::size_t(std::max<std::int64_t>(rows, 1)));
  const std::int64_t count =
      inRowParts(rows, [&](std::int64_t index, std::int64_t first, std::int64_t n) {
        // Each part's losses are means over its rows: weighted by its share, they sum to the
        // batch's.
        const double share = double(n) / double(rows);
        auto [mse, kl] = losses(inputs.narrow(0, first, n), targets.narrow(0, first, n),
                                noise.defined() ? noise.narrow(0, first, n) : noise);
        Part& part = parts[std::size_t(index)];
        part.mse = mse.detach() * share;
        part.kl = kl.detach() * share;
        const torch::Tensor total = (mse + klWeight * kl) * (share * lossWeight);
        part.total = (mse.detach() + klWeight * kl.detach()) * share;
        part.gradients = torch::autograd::grad({total}, params, {}, false, false, true);
      });
  parts.resize(std::size_t(count));
  Part sum = std::move(parts.front());
  for (std::size_t p = 1; p < parts.size(); ++p) {
    sum.total = sum.total + parts[p].total;
    sum.mse = sum.mse + parts[p].mse;
    sum.kl = sum.kl + parts[p].kl;
    for (std::size_t i = 0; i < params.size(); ++i)
      if (parts[p].gradients[i].defined())
        sum.gradients[i] = sum.gradients[i].defined() ? sum.gradients[i] + parts[p].gradients[i]
                                                      : parts[p].gradients[i];
  }
  // Adam's zero_grad detaches the gradients in place, which a view refuses.
  for (std::size_t i = 0; i < params.size(); ++i)
    if (const torch::Tensor& gradient = sum.gradients[i]; gradient.defined())
      params[i].mutable_grad() = gradient.is_view() ? gradient.clone() : gradient;
  return {sum.total, sum.mse, sum.kl};
}

torch::Tensor TorchFingerModel::batchNoise(std::int64_t, std::int64_t, bool) {
  return {};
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

namespace {

/// The count of the last setComputeThreads (libtorch's own count drops to 1 while parts run).
std::atomic<int> computeThreads{1};

/// OpenBLAS starts its own threads, which torch::set_num_threads does not control.
void setBlasThreads(int threads) {
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(threads);
}

} // namespace

void setComputeThreads(int threads) {
  threads = std::max(1, threads);
  computeThreads = threads;
  torch::set_num_threads(threads);
  setBlasThreads(threads);
}

std::int64_t inRowParts(std::int64_t rows,
                        const std::function<void(std::int64_t, std::int64_t, std::int64_t)>& part) {
  const std::int64_t parts = std::min<std::int64_t>(computeThreads, rows);
  if (parts <= 1) {
    part(0, 0, rows);
    return 1;
  }
  const bool inference = c10::InferenceMode::is_enabled();
  const bool grad = torch::GradMode::is_enabled();
  std::vector<std::exception_ptr> failures(static_cast<std::size_t>(parts));
  const auto runPart = [&](std::int64_t index) {
    try {
      // Thread-local in libtorch: each part's thread sets them for itself.
      c10::InferenceMode inferenceGuard(inference);
      torch::AutoGradMode gradGuard(grad);
      torch::set_num_threads(1);
      const std::int64_t first = rows * index / parts, last = rows * (index + 1) / parts;
      part(index, first, last - first);
    } catch (...) {
      failures[std::size_t(index)] = std::current_exception();
    }
  };
  // OpenBLAS's thread count is the process's: one while the parts run, each part then
  // multiplying on its own thread.
  setBlasThreads(1);
  std::vector<std::thread> workers;
  for (std::int64_t index = 1; index < parts; ++index)
    workers.emplace_back(runPart, index);
  runPart(0);
  for (std::thread& worker : workers)
    worker.join();
  setComputeThreads(computeThreads);
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
  return parts;
}

torch::Tensor catRowParts(std::int64_t rows,
                          const std::function<torch::Tensor(std::int64_t, std::int64_t)>& part) {
  std::vector<torch::Tensor> results(std::size_t(std::max<std::int64_t>(computeThreads, 1)));
  const std::int64_t parts =
      inRowParts(rows, [&](std::int64_t index, std::int64_t first, std::int64_t count) {
        results[std::size_t(index)] = part(first, count);
      });
  results.resize(std::size_t(parts));
  return parts == 1 ? results.front() : torch::cat(results, 0);
}

double measureMatmulGflops(int n, int repeats) {
  c10::InferenceMode guard;
  const torch::Tensor a = torch::rand({n, n}), b = torch::rand({n, n});
  torch::Tensor c = torch::mm(a, b);
  // 1.5 s of products first: a new process's products come up to speed that slowly
  // (OpenBLAS's threads, the cores' clocks, the pages of new buffers); after half a second
  // 2000^3 still read 130 GFLOP/s where it then reads 195.
  const auto warmUp = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - warmUp < std::chrono::milliseconds(1500))
    c = torch::mm(a, b);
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
