#include "core/models/Architectures.h"
#include "core/models/TorchModel.h"

#include <optional>

namespace twh {

namespace {

using torch::autograd::AutogradContext;
using torch::autograd::variable_list;

/// An LSTM layer's recurrence from a zero state with a backward pass of its own: the gradient
/// of the recurrent weights is one product over all frames, where libtorch's autograd of
/// torch::lstm adds a weight-sized product of one frame's rows into it at every frame (two
/// passes over 4 x recurrent^2 floats per frame for a product of a few rows).
/// inputGates: batch x frames x 4 recurrent, the input projection of every frame with both
/// biases, gates in libtorch's order (input, forget, cell, output); weightHh: 4 recurrent x
/// recurrent. Returns the hidden states, batch x frames x recurrent.
struct LstmRecurrence : torch::autograd::Function<LstmRecurrence> {
  static torch::Tensor forward(AutogradContext* context, const torch::Tensor& inputGates,
                               const torch::Tensor& weightHh) {
    const std::int64_t batch = inputGates.size(0), frames = inputGates.size(1);
    const std::int64_t r = weightHh.size(1);
    // Frame-major: each frame's activated gates, cells and tanh(cells) for the backward pass.
    const torch::Tensor gates = torch::empty({frames, batch, 4 * r});
    const torch::Tensor cells = torch::empty({frames, batch, r});
    const torch::Tensor cellTanhs = torch::empty({frames, batch, r});
    const torch::Tensor hidden = torch::empty({batch, frames, r});
    // Each frame adds h(t - 1) * weightHh^T to its input gates: 16 or 32 rows against the
    // whole recurrent matrix, packed once here.
    const torch::Tensor weights = weightHh.contiguous();
    std::optional<PackedRightMatrix> recurrent;
    if (frames > 1)
      recurrent.emplace(matrixOf(weights).transposed(), batch, frames * r, 4 * r, true);
    for (std::int64_t t = 0; t < frames; ++t) {
      torch::Tensor g = gates[t];
      g.copy_(inputGates.select(1, t));
      if (t > 0)
        recurrent->multiply(hidden.select(1, t - 1).data_ptr<float>(), g.data_ptr<float>());
      g.narrow(1, 0, 2 * r).sigmoid_();
      g.narrow(1, 2 * r, r).tanh_();
      g.narrow(1, 3 * r, r).sigmoid_();
      torch::Tensor c = cells[t];
      if (t == 0) {
        torch::mul_out(c, g.narrow(1, 0, r), g.narrow(1, 2 * r, r));
      } else {
        torch::mul_out(c, g.narrow(1, r, r), cells[t - 1]);
        c.addcmul_(g.narrow(1, 0, r), g.narrow(1, 2 * r, r));
      }
      torch::Tensor cellTanh = cellTanhs[t], h = hidden.select(1, t);
      torch::tanh_out(cellTanh, c);
      torch::mul_out(h, g.narrow(1, 3 * r, r), cellTanh);
    }
    context->save_for_backward({weightHh, hidden});
    context->saved_data["gates"] = gates;
    context->saved_data["cells"] = cells;
    context->saved_data["cellTanhs"] = cellTanhs;
    return hidden;
  }

  static variable_list backward(AutogradContext* context, variable_list gradients) {
    const variable_list saved = context->get_saved_variables();
    const torch::Tensor &weightHh = saved[0], &hidden = saved[1];
    const torch::Tensor gates = context->saved_data["gates"].toTensor();
    const torch::Tensor cells = context->saved_data["cells"].toTensor();
    const torch::Tensor cellTanhs = context->saved_data["cellTanhs"].toTensor();
    const std::int64_t frames = gates.size(0), batch = gates.size(1), r = weightHh.size(1);
    const torch::Tensor gradHidden = gradients[0].contiguous();
    const torch::Tensor gradGates = torch::empty({batch, frames, 4 * r});
    // The gradients reaching frame t's hidden state and cell from frame t + 1.
    torch::Tensor laterHidden = torch::zeros({batch, r}), laterCell = torch::zeros({batch, r});
    const float* g = gates.data_ptr<float>();
    const float* c = cells.data_ptr<float>();
    const float* ct = cellTanhs.data_ptr<float>();
    const float* dOut = gradHidden.data_ptr<float>();
    float* dGates = gradGates.data_ptr<float>();
    const float* dLaterH = laterHidden.data_ptr<float>();
    float* dLaterC = laterCell.data_ptr<float>();
    const torch::Tensor weights = weightHh.contiguous();
    std::optional<PackedRightMatrix> recurrent;
    if (frames > 1) recurrent.emplace(matrixOf(weights), batch, frames * 4 * r, r, false);
    for (std::int64_t t = frames - 1; t >= 0; --t) {
      for (std::int64_t b = 0; b < batch; ++b) {
        const float* gate = g + (t * batch + b) * 4 * r;
        const float* cellTanh = ct + (t * batch + b) * r;
        const float* previousCell = t > 0 ? c + ((t - 1) * batch + b) * r : nullptr;
        const float* dOutput = dOut + (b * frames + t) * r;
        float* dGate = dGates + (b * frames + t) * 4 * r;
        for (std::int64_t j = 0; j < r; ++j) {
          const float i = gate[j], f = gate[r + j], cellGate = gate[2 * r + j];
          const float o = gate[3 * r + j], tanhC = cellTanh[j];
          const float dh = dOutput[j] + dLaterH[b * r + j];
          const float dc = dh * o * (1.0f - tanhC * tanhC) + dLaterC[b * r + j];
          const float previous = previousCell ? previousCell[j] : 0.0f;
          dGate[j] = dc * cellGate * i * (1.0f - i);
          dGate[r + j] = dc * previous * f * (1.0f - f);
          dGate[2 * r + j] = dc * i * (1.0f - cellGate * cellGate);
          dGate[3 * r + j] = dh * tanhC * o * (1.0f - o);
          dLaterC[b * r + j] = dc * f;
        }
      }
      if (t > 0)
        recurrent->multiply(gradGates.select(1, t).data_ptr<float>(),
                            laterHidden.data_ptr<float>());
    }
    // Frame t's gates multiply the hidden state of frame t - 1 (zero before the first).
    const torch::Tensor previousHidden =
        torch::constant_pad_nd(hidden.narrow(1, 0, frames - 1), {0, 0, 1, 0});
    const torch::Tensor gradWeightHh = torch::empty({4 * r, r});
    multiply(matrixOf(gradGates.view({batch * frames, 4 * r})).transposed(),
             matrixOf(previousHidden.view({batch * frames, r})), matrixOf(gradWeightHh));
    return {gradGates, gradWeightHh};
  }
};

/// Two Linear+ReLU encoders, one LSTM layer, a Linear+ReLU decoder and a linear output.
struct LstmNetImpl : torch::nn::Module {
  LstmNetImpl(int inputs, int hidden, int recurrent, int outputs)
      : encoder1(register_module("encoder1", torch::nn::Linear(inputs, hidden))),
        encoder2(register_module("encoder2", torch::nn::Linear(hidden, hidden))),
        lstm(register_module(
            "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(hidden, recurrent).batch_first(true)))),
        decoder(register_module("decoder", torch::nn::Linear(recurrent, hidden))),
        out(register_module("out", torch::nn::Linear(hidden, outputs))) {}

  /// x: batch x frames x inputs -> batch x frames x outputs, from a zero state; what training
  /// runs (the recurrence by LstmRecurrence).
  torch::Tensor forward(const torch::Tensor& x) {
    const torch::Tensor encoded = encode(x);
    const auto& p = lstm->named_parameters();
    const torch::Tensor inputGates =
        linear(encoded, p["weight_ih_l0"], p["bias_ih_l0"] + p["bias_hh_l0"]);
    return decode(LstmRecurrence::apply(inputGates, p["weight_hh_l0"]));
  }

  /// The per-frame stages around the recurrence: synthesis runs them on the take's frames
  /// once, and only the recurrence on overlapping segments.
  torch::Tensor encode(const torch::Tensor& x) {
    return torch::relu(linear(torch::relu(linear(x, encoder1)), encoder2));
  }
  torch::Tensor recur(const torch::Tensor& encoded) { return std::get<0>(lstm(encoded)); }
  torch::Tensor decode(const torch::Tensor& h) {
    return linear(torch::relu(linear(h, decoder)), out);
  }

  torch::nn::Linear encoder1, encoder2;
  torch::nn::LSTM lstm;
  torch::nn::Linear decoder, out;
};
TORCH_MODULE(LstmNet);

class LstmModel final : public TorchFingerModel {
public:
  LstmModel(const ModelSpec& spec, std::uint64_t seed)
      : TorchFingerModel(spec),
        net_((torch::manual_seed(seed),
              LstmNet(spec.inputDim, spec.sizes.hidden, spec.sizes.recurrent, spec.outputDim))) {}

  std::size_t historyFrames() const override { return 0; }

  std::vector<float> synthesize(std::span<const float> inputs, std::size_t frames,
                                std::uint64_t) override {
    c10::InferenceMode guard;
    net_->eval();
    const torch::Tensor encoded = net_->encode(takeTensor(inputs, frames));
    if (exactRecurrence()) return toVector(net_->decode(net_->recur(encoded)));
    const Segments segments = segmentsOf(std::int64_t(frames), spec().trainSteps);
    const torch::Tensor split = segments.split(encoded);
    const torch::Tensor recurred =
        catRowParts(split.size(0), [&](std::int64_t first, std::int64_t count) {
          return net_->recur(split.narrow(0, first, count));
        });
    return toVector(net_->decode(segments.join(recurred, std::int64_t(frames))));
  }

protected:
  torch::nn::Module& module() override { return *net_; }

  // Each of a window's frames is a step of small operations, forward and backward.
  bool trainsInRowParts() const override { return true; }

  std::array<torch::Tensor, 2> losses(const torch::Tensor& inputs, const torch::Tensor& targets,
                                      const torch::Tensor&) override {
    return {torch::mse_loss(net_->forward(inputs), targets), torch::zeros({})};
  }

private:
  LstmNet net_;
};

} // namespace

std::unique_ptr<FingerModel> makeLstmModel(const ModelSpec& spec, std::uint64_t seed) {
  return std::make_unique<LstmModel>(spec, seed);
}

} // namespace twh
