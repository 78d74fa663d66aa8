#include "core/models/Architectures.h"
#include "core/models/FingertipLoss.h"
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

/// Hamilton product of quaternion tensors (..., 4) stored (w, x, y, z).
torch::Tensor quatMultiply(const torch::Tensor& a, const torch::Tensor& b) {
  const auto aw = a.select(-1, 0), ax = a.select(-1, 1), ay = a.select(-1, 2), az = a.select(-1, 3);
  const auto bw = b.select(-1, 0), bx = b.select(-1, 1), by = b.select(-1, 2), bz = b.select(-1, 3);
  return torch::stack({aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                       aw * by - ax * bz + ay * bw + az * bx,
                       aw * bz + ax * by - ay * bx + az * bw},
                      -1);
}

/// Vectors v (..., 3) rotated by unit quaternions q (..., 4): v + w t + u x t, t = 2 u x v.
torch::Tensor quatRotate(const torch::Tensor& q, const torch::Tensor& v) {
  const torch::Tensor u = q.slice(-1, 1, 4);
  const torch::Tensor w = v.expand_as(u);
  const torch::Tensor t = 2.0 * torch::cross(u, w, -1);
  return w + q.slice(-1, 0, 1) * t + torch::cross(u, t, -1);
}

/// FingertipLoss as tensors: decodes normalised outputs to fingertip positions in the wrist
/// frame the way decodeFingerRotations and fingertipPositions do, differentiably.
class FingertipKinematics {
public:
  explicit FingertipKinematics(const FingertipLoss& loss)
      : weight_(loss.weight), layout_(loss.layout) {
    const auto values = std::ptrdiff_t(layout_.fingerValueDim());
    mean_ = torch::tensor(
        std::vector<float>(loss.outputs.mean.begin(), loss.outputs.mean.begin() + values));
    std_ = torch::tensor(
        std::vector<float>(loss.outputs.std.begin(), loss.outputs.std.begin() + values));
    axes_ = vectors(loss.axes);
    joints_ = vectors(loss.chains.joints);
    tips_ = vectors(loss.chains.tips);
  }

  double weight() const { return weight_; }

  /// Normalised outputs (..., >= fingerValueDim) -> fingertips (..., fingertipCount, 3).
  torch::Tensor fingertips(const torch::Tensor& normalised) const {
    const torch::Tensor values =
        normalised.slice(-1, 0, std::int64_t(layout_.fingerValueDim())) * std_ + mean_;
    std::vector<torch::Tensor> rotation(layout_.fingerJointCount());
    std::int64_t axis = 0;
    for (std::size_t hand = 0; hand < 2; ++hand) {
      const auto base = std::int64_t(layout_.handOffset(hand));
      const std::vector<std::size_t>& proximalJoints = layout_.proximal[hand];
      const std::vector<std::size_t>& distalJoints = layout_.distal[hand];
      const auto proximalCount = std::int64_t(proximalJoints.size());
      const auto distalCount = std::int64_t(distalJoints.size());
      std::vector<std::int64_t> shape(values.sizes().begin(), values.sizes().end() - 1);
      shape.insert(shape.end(), {proximalCount, 4});
      torch::Tensor proximal = values.slice(-1, base, base + 4 * proximalCount).reshape(shape);
      proximal = proximal / proximal.norm(2, -1, true).clamp_min(1e-8);
      const torch::Tensor half =
          0.5 * values.slice(-1, base + 4 * proximalCount, base + 4 * proximalCount + distalCount)
                    .unsqueeze(-1);
      const torch::Tensor distal = torch::cat(
          {torch::cos(half), torch::sin(half) * axes_.slice(0, axis, axis + distalCount)}, -1);
      axis += distalCount;
      for (std::size_t k = 0; k < proximalJoints.size(); ++k)
        rotation[proximalJoints[k]] = proximal.select(-2, std::int64_t(k));
      for (std::size_t k = 0; k < distalJoints.size(); ++k)
        rotation[distalJoints[k]] = distal.select(-2, std::int64_t(k));
    }
    std::vector<torch::Tensor> tips;
    for (std::size_t c = 0; c < layout_.chains.size(); ++c) {
      const FingerChainRange& chain = layout_.chains[c];
      torch::Tensor orientation, position;
      for (std::size_t k = chain.first; k < chain.first + chain.count; ++k) {
        const torch::Tensor offset = joints_[std::int64_t(k)];
        position = orientation.defined() ? position + quatRotate(orientation, offset)
                                         : offset.expand_as(rotation[k].slice(-1, 1, 4));
        orientation = orientation.defined() ? quatMultiply(orientation, rotation[k]) : rotation[k];
      }
      tips.push_back(position + quatRotate(orientation, tips_[std::int64_t(c)]));
    }
    return torch::stack(tips, -2);
  }

  /// Mean over fingertips and frames of the squared distance (cm^2).
  torch::Tensor loss(const torch::Tensor& outputs, const torch::Tensor& targets) const {
    return (fingertips(outputs) - fingertips(targets)).pow(2).sum(-1).mean();
  }

private:
  static torch::Tensor vectors(const std::vector<glm::dvec3>& values) {
    std::vector<float> flat;
    for (const glm::dvec3& v : values)
      flat.insert(flat.end(), {float(v.x), float(v.y), float(v.z)});
    return torch::tensor(flat).reshape({std::int64_t(values.size()), 3});
  }

  double weight_;
  SynthesisLayout layout_;
  torch::Tensor mean_, std_, axes_, joints_, tips_;
};

class TcnModel final : public TorchFingerModel {
public:
  TcnModel(const ModelSpec& spec, std::uint64_t seed)
      : TorchFingerModel(spec),
        net_((torch::manual_seed(seed), TcnNet(spec.inputDim, spec.sizes.hidden, spec.outputDim))) {
  }

  std::size_t historyFrames() const override { return kReceptiveField - 1; }

  std::optional<std::string> useFingertipLoss(const FingertipLoss& loss) override {
    if (!(loss.weight > 0.0)) return "the fingertip-loss weight must be positive";
    if (loss.outputs.dim() != std::size_t(spec().outputDim) ||
        loss.layout.outputDim() != std::size_t(spec().outputDim))
      return "the fingertip loss needs the " + std::to_string(spec().outputDim) +
             "-value layout and output normalisation";
    fingertips_.emplace(loss);
    return std::nullopt;
  }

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
                                      const torch::Tensor&) override {
    const torch::Tensor y = net_->forward(inputs.transpose(1, 2)).transpose(1, 2);
    torch::Tensor loss = torch::mse_loss(y, targets);
    if (fingertips_) loss = loss + fingertips_->weight() * fingertips_->loss(y, targets);
    return {loss, torch::zeros({})};
  }

private:
  TcnNet net_;
  std::optional<FingertipKinematics> fingertips_;
};

} // namespace

std::unique_ptr<FingerModel> makeTcnModel(const ModelSpec& spec, std::uint64_t seed) {
  return std::make_unique<TcnModel>(spec, seed);
}

} // namespace twh
