#include "core/models/Architectures.h"
#include "core/models/TorchModel.h"

namespace twh {

namespace {

/// Two Linear+ReLU encoders, one LSTM layer, a Linear+ReLU decoder and a linear output.
struct LstmNetImpl : torch::nn::Module {
  LstmNetImpl(int inputs, int hidden, int recurrent, int outputs)
      : encoder1(register_module("encoder1", torch::nn::Linear(inputs, hidden))),
        encoder2(register_module("encoder2", torch::nn::Linear(hidden, hidden))),
        lstm(register_module(
            "lstm", torch::nn::LSTM(torch::nn::LSTMOptions(hidden, recurrent).batch_first(true)))),
        decoder(register_module("decoder", torch::nn::Linear(recurrent, hidden))),
        out(register_module("out", torch::nn::Linear(hidden, outputs))) {}

  /// x: batch x frames x inputs -> batch x frames x outputs, from a zero state.
  torch::Tensor forward(const torch::Tensor& x) { return decode(recur(encode(x))); }

  /// The per-frame stages around the recurrence: synthesis runs them on the take's frames
  /// once, and only the recurrence on overlapping segments.
  torch::Tensor encode(const torch::Tensor& x) {
    return torch::relu(encoder2(torch::relu(encoder1(x))));
  }
  torch::Tensor recur(const torch::Tensor& encoded) { return std::get<0>(lstm(encoded)); }
  torch::Tensor decode(const torch::Tensor& h) { return out(torch::relu(decoder(h))); }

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
