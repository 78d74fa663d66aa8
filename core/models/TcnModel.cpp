#include "core/models/Architectures.h"
#include "core/models/TorchModel.h"

namespace twh {

namespace {

constexpr std::int64_t kFirstKernel = 25;
constexpr std::int64_t kReceptiveField = 100; // 1 + 24 + 1*25 + 1*50 frames (10 s at 10 fps)

/// Causal dilated convolution stack: conv k=25 (frames t-24..t), conv k=2 dilation 25, conv
/// k=2 dilation 50, a 1x1 conv and a 1x1 output conv, ReLU between. Each output frame sees
/// exactly the previous 100 input frames. Valid (unpadded) convolutions: a sequence of L
/// frames gives L - 99 outputs.
struct TcnNetImpl : torch::nn::Module {
  TcnNetImpl(int inputs, int hidden, int outputs)
      : first(register_module(
            "first", torch::nn::Conv1d(torch::nn::Conv1dOptions(inputs, hidden, kFirstKernel)))),
        second(register_module(
            "second", torch::nn::Conv1d(torch::nn::Conv1dOptions(hidden, hidden, 2).dilation(25)))),
        third(register_module(
            "third", torch::nn::Conv1d(torch::nn::Conv1dOptions(hidden, hidden, 2).dilation(50)))),
        mix(register_module("mix", torch::nn::Conv1d(torch::nn::Conv1dOptions(hidden, hidden, 1)))),
        out(register_module("out",
                            torch::nn::Conv1d(torch::nn::Conv1dOptions(hidden, outputs, 1)))) {}

  /// x: batch x inputs x frames -> batch x outputs x (frames - 99).
  torch::Tensor forward(torch::Tensor x) {
    x = torch::relu(first(x));
    x = torch::relu(second(x));
    x = torch::relu(third(x));
    x = torch::relu(mix(x));
    return out(x);
  }

  torch::nn::Conv1d first, second, third, mix, out;
};
TORCH_MODULE(TcnNet);

class TcnModel final : public TorchFingerModel {
public:
  TcnModel(const ModelSpec& spec, std::uint64_t seed)
      : TorchFingerModel(spec),
        net_((torch::manual_seed(seed), TcnNet(spec.inputDim, spec.sizes.hidden, spec.outputDim))) {
  }

  std::size_t historyFrames() const override { return kReceptiveField - 1; }

  std::vector<float> synthesize(std::span<const float> inputs, std::size_t frames,
                                std::uint64_t) override {
    c10::InferenceMode guard;
    net_->eval();
    // Zero (mean) frames before the take, then one pass over the whole take.
    const torch::Tensor x = torch::constant_pad_nd(takeTensor(inputs, frames).transpose(1, 2),
                                                   {kReceptiveField - 1, 0});
    return toVector(net_->forward(x).transpose(1, 2));
  }

protected:
  torch::nn::Module& module() override { return *net_; }

  std::array<torch::Tensor, 2> losses(const torch::Tensor& inputs, const torch::Tensor& targets,
                                      bool) override {
    const torch::Tensor y = net_->forward(inputs.transpose(1, 2)).transpose(1, 2);
    return {torch::mse_loss(y, targets), torch::zeros({})};
  }

private:
  TcnNet net_;
};

} // namespace

std::unique_ptr<FingerModel> makeTcnModel(const ModelSpec& spec, std::uint64_t seed) {
  return std::make_unique<TcnModel>(spec, seed);
}

} // namespace twh
