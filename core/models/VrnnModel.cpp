#include "core/models/Architectures.h"
#include "core/models/TorchModel.h"

#include <ATen/CPUGeneratorImpl.h>

namespace twh {

namespace {

/// bias + x @ wt, with wt the transposed (K x N) view of an N x K weight. A single row goes
/// through a matrix-vector product: OpenBLAS 0.3.21 packs the whole weight for a one-row
/// matrix product, which costs more than the product itself.
torch::Tensor affine(const torch::Tensor& bias, const torch::Tensor& x, const torch::Tensor& wt) {
  if (x.size(0) == 1) return torch::addmv(bias, wt.t(), x[0]).unsqueeze(0);
  return torch::addmm(bias, x, wt);
}

/// acc + x @ wt, by the same rule.
torch::Tensor accumulate(const torch::Tensor& acc, const torch::Tensor& x,
                         const torch::Tensor& wt) {
  if (x.size(0) == 1) return torch::addmv(acc[0], wt.t(), x[0]).unsqueeze(0);
  return torch::addmm(acc, x, wt);
}

/// The rest of a two-layer Linear+ReLU block after its first pre-activation, then the output.
torch::Tensor mlp(const torch::nn::Linear& out, const torch::nn::Linear& second,
                  const torch::Tensor& first) {
  const torch::Tensor hidden =
      torch::relu(affine(second->bias, torch::relu(first), second->weight.t()));
  return affine(out->bias, hidden, out->weight.t());
}

/// Conditional VRNN. Per frame t with condition x_t (the body and voice) and output y_t
/// (the fingers), from the top hidden state h of a stack of LSTMs:
///   prior   (h, x_t)      -> Linear+ReLU, Linear+ReLU, Linear -> mean, log-variance of z_t
///   encoder (h, x_t, y_t) -> the same shape: the posterior of z_t (training only)
///   decoder (h, x_t, z_t) -> Linear+ReLU, Linear+ReLU, Linear -> y_t
///   LSTM stack input (x_t, y_t, z_t): the captured y_t in training, the decoded one when
///   synthesizing.
/// The x_t terms of the first layers do not depend on the recurrence, so they are computed
/// for all frames in one matrix product before the step loop (same arithmetic, fewer
/// matrix-vector passes over the weights).
struct VrnnNetImpl : torch::nn::Module {
  VrnnNetImpl(const ModelSpec& spec)
      : in(spec.inputDim), out(spec.outputDim), rec(spec.sizes.recurrent),
        latent(spec.sizes.latent),
        priorIn(register_module("prior1", torch::nn::Linear(rec + in, spec.sizes.hidden))),
        prior2(register_module("prior2", torch::nn::Linear(spec.sizes.hidden, spec.sizes.hidden))),
        priorOut(register_module("prior3", torch::nn::Linear(spec.sizes.hidden, 2 * latent))),
        encoderIn(
            register_module("encoder1", torch::nn::Linear(rec + in + out, spec.sizes.hidden))),
        encoder2(
            register_module("encoder2", torch::nn::Linear(spec.sizes.hidden, spec.sizes.hidden))),
        encoderOut(register_module("encoder3", torch::nn::Linear(spec.sizes.hidden, 2 * latent))),
        decoderIn(
            register_module("decoder1", torch::nn::Linear(rec + in + latent, spec.sizes.hidden))),
        decoder2(
            register_module("decoder2", torch::nn::Linear(spec.sizes.hidden, spec.sizes.hidden))),
        decoderOut(register_module("decoder3", torch::nn::Linear(spec.sizes.hidden, out))) {
    const double bound = 1.0 / std::sqrt(double(rec));
    for (int layer = 0; layer < spec.sizes.layers; ++layer) {
      const std::int64_t inputs = layer == 0 ? in + out + latent : rec;
      const std::string n = std::to_string(layer);
      weightIh.push_back(register_parameter(
          "lstm" + n + "_weight_ih", torch::empty({4 * rec, inputs}).uniform_(-bound, bound)));
      weightHh.push_back(register_parameter("lstm" + n + "_weight_hh",
                                            torch::empty({4 * rec, rec}).uniform_(-bound, bound)));
      bias.push_back(register_parameter("lstm" + n + "_bias",
                                        torch::empty({4 * rec}).uniform_(-bound, bound)));
    }
  }

  static torch::Tensor cols(const torch::Tensor& w, std::int64_t first, std::int64_t count) {
    return w.narrow(1, first, count).t();
  }

  struct Sequence {
    torch::Tensor outputs;    // batch x steps x out
    torch::Tensor klPerFrame; // batch x steps (training) or empty
  };

  /// Runs the recurrence over x (batch x steps x in). With y (training), z is drawn from the
  /// posterior (noise `eps`, batch x steps x latent) and y feeds the LSTMs; without, z is
  /// drawn from the prior and the decoded output feeds them.
  Sequence run(const torch::Tensor& x, const torch::Tensor& y, const torch::Tensor& eps) {
    const bool teacher = y.defined();
    const std::int64_t batch = x.size(0), steps = x.size(1);
    const torch::Tensor xPrior =
        torch::addmm(priorIn->bias, x.reshape({-1, in}), cols(priorIn->weight, rec, in))
            .view({batch, steps, -1});
    const torch::Tensor xDecoder =
        torch::addmm(decoderIn->bias, x.reshape({-1, in}), cols(decoderIn->weight, rec, in))
            .view({batch, steps, -1});
    const torch::Tensor xLstm = torch::addmm(bias[0], x.reshape({-1, in}), cols(weightIh[0], 0, in))
                                    .view({batch, steps, -1});
    torch::Tensor xEncoder;
    if (teacher)
      xEncoder =
          torch::addmm(encoderIn->bias, x.reshape({-1, in}), cols(encoderIn->weight, rec, in))
              .view({batch, steps, -1});
    const torch::Tensor priorH = cols(priorIn->weight, 0, rec),
                        decoderH = cols(decoderIn->weight, 0, rec),
                        decoderZ = cols(decoderIn->weight, rec + in, latent),
                        lstmY = cols(weightIh[0], in, out),
                        lstmZ = cols(weightIh[0], in + out, latent);
    torch::Tensor encoderH, encoderY;
    if (teacher)
      encoderH = cols(encoderIn->weight, 0, rec), encoderY = cols(encoderIn->weight, rec + in, out);

    const std::size_t layers = weightIh.size();
    std::vector<torch::Tensor> h(layers, torch::zeros({batch, rec})),
        c(layers, torch::zeros({batch, rec}));
    std::vector<torch::Tensor> outputs, kls;
    for (std::int64_t t = 0; t < steps; ++t) {
      const torch::Tensor& top = h.back();
      const torch::Tensor prior =
          mlp(priorOut, prior2, accumulate(xPrior.select(1, t), top, priorH));
      const torch::Tensor priorMean = prior.narrow(1, 0, latent),
                          priorLogVar = prior.narrow(1, latent, latent);
      torch::Tensor z;
      if (teacher) {
        const torch::Tensor yt = y.select(1, t);
        const torch::Tensor post =
            mlp(encoderOut, encoder2,
                accumulate(accumulate(xEncoder.select(1, t), top, encoderH), yt, encoderY));
        const torch::Tensor mean = post.narrow(1, 0, latent),
                            logVar = post.narrow(1, latent, latent);
        z = mean + torch::exp(0.5 * logVar) * eps.select(1, t);
        kls.push_back(
            0.5 * (priorLogVar - logVar +
                   (torch::exp(logVar) + (mean - priorMean).pow(2)) / torch::exp(priorLogVar) - 1)
                      .sum(1));
      } else {
        z = priorMean + torch::exp(0.5 * priorLogVar) * eps.select(1, t);
      }
      const torch::Tensor decoded =
          mlp(decoderOut, decoder2,
              accumulate(accumulate(xDecoder.select(1, t), top, decoderH), z, decoderZ));
      outputs.push_back(decoded);
      torch::Tensor input = accumulate(
          accumulate(xLstm.select(1, t), teacher ? y.select(1, t) : decoded, lstmY), z, lstmZ);
      for (std::size_t l = 0; l < layers; ++l) {
        const torch::Tensor gates =
            l == 0 ? accumulate(input, h[l], weightHh[l].t())
                   : accumulate(affine(bias[l], input, weightIh[l].t()), h[l], weightHh[l].t());
        const auto g = gates.chunk(4, 1);
        c[l] = torch::sigmoid(g[1]) * c[l] + torch::sigmoid(g[0]) * torch::tanh(g[2]);
        h[l] = torch::sigmoid(g[3]) * torch::tanh(c[l]);
        input = h[l];
      }
    }
    return {torch::stack(outputs, 1), teacher ? torch::stack(kls, 1) : torch::Tensor()};
  }

  std::int64_t in, out, rec, latent;
  torch::nn::Linear priorIn, prior2, priorOut, encoderIn, encoder2, encoderOut, decoderIn, decoder2,
      decoderOut;
  std::vector<torch::Tensor> weightIh, weightHh, bias;
};
TORCH_MODULE(VrnnNet);

class VrnnModel final : public TorchFingerModel {
public:
  VrnnModel(const ModelSpec& spec, std::uint64_t seed)
      : TorchFingerModel(spec), net_((torch::manual_seed(seed), VrnnNet(spec))) {}

  std::size_t historyFrames() const override { return 0; }

  std::vector<float> synthesize(std::span<const float> inputs, std::size_t frames,
                                std::uint64_t seed) override {
    c10::InferenceMode guard;
    net_->eval();
    at::Generator generator = at::detail::createCPUGenerator(seed);
    const torch::Tensor eps = torch::randn({1, std::int64_t(frames), net_->latent}, generator);
    const torch::Tensor x = takeTensor(inputs, frames);
    if (exactRecurrence()) return toVector(net_->run(x, torch::Tensor(), eps).outputs);
    // Each frame keeps in its segment the noise it has in the sequential order.
    const Segments segments = segmentsOf(std::int64_t(frames), spec().trainSteps);
    const torch::Tensor xs = segments.split(x), noise = segments.split(eps);
    const torch::Tensor outputs = catRowParts(xs.size(0), [&](std::int64_t first,
                                                              std::int64_t count) {
      return net_->run(xs.narrow(0, first, count), torch::Tensor(), noise.narrow(0, first, count))
          .outputs;
    });
    return toVector(segments.join(outputs, std::int64_t(frames)));
  }

protected:
  torch::nn::Module& module() override { return *net_; }

  std::array<torch::Tensor, 2> losses(const torch::Tensor& inputs, const torch::Tensor& targets,
                                      const torch::Tensor& eps) override {
    const auto sequence = net_->run(inputs, targets, eps);
    return {torch::mse_loss(sequence.outputs, targets),
            sequence.klPerFrame.mean() / double(spec().outputDim)};
  }

  torch::Tensor batchNoise(std::int64_t batch, std::int64_t frames, bool training) override {
    // Evaluation uses the posterior mean, so validation losses are deterministic.
    return training ? torch::randn({batch, frames, net_->latent})
                    : torch::zeros({batch, frames, net_->latent});
  }

  // A step is a few hundred small operations per frame.
  bool trainsInRowParts() const override { return true; }

private:
  VrnnNet net_;
};

} // namespace

std::unique_ptr<FingerModel> makeVrnnModel(const ModelSpec& spec, std::uint64_t seed) {
  return std::make_unique<VrnnModel>(spec, seed);
}

} // namespace twh
