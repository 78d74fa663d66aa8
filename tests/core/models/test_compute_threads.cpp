// Recurrent synthesis and training on two compute threads run in row parts, each part on
// a thread of its own (TorchModel.h, inRowParts): the same numbers as on one thread, up to
// the order of float sums.
#include "core/models/FingerModel.h"
#include "tests/core/models/TestValues.h"
#include "tests/core/models/TwhLayout.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

using namespace twh;
using namespace twh::test;

namespace {

std::vector<float> allParameters(FingerModel& model) {
  std::vector<float> out;
  for (const ParameterView& p : model.parameters())
    out.insert(out.end(), p.data, p.data + p.count);
  return out;
}

/// Restores one compute thread however the test ends.
struct ComputeThreads {
  explicit ComputeThreads(int n) { setComputeThreads(n); }
  ~ComputeThreads() { setComputeThreads(1); }
};

} // namespace

TEST_CASE("recurrent synthesis on two threads gives the outputs of one thread") {
  const Architecture architecture = GENERATE(Architecture::Lstm, Architecture::Vrnn);
  INFO(architectureName(architecture));
  // 600 frames: a batch of 18 segments (small preset), 9 a thread.
  const std::vector<float> inputs = normalValues(600 * kInputDim, 11);
  auto model = createFingerModel(twhModelSpec(architecture, Preset::Small), 5);
  std::vector<float> oneThread, twoThreads;
  {
    ComputeThreads threads(1);
    oneThread = model->synthesize(inputs, 600, 3);
  }
  {
    ComputeThreads threads(2);
    twoThreads = model->synthesize(inputs, 600, 3);
    CHECK(model->synthesize(inputs, 600, 3) == twoThreads);
  }
  double scale = 0.0;
  for (float v : oneThread)
    scale = std::max(scale, double(std::fabs(v)));
  REQUIRE(scale > 0.01);
  REQUIRE(oneThread.size() == twoThreads.size());
  CHECK(largestDifference(oneThread, twoThreads) < 1e-5 * scale);
}

TEST_CASE("recurrent training steps on two threads give the losses and parameters of one") {
  const Architecture architecture = GENERATE(Architecture::Lstm, Architecture::Vrnn);
  INFO(architectureName(architecture));
  const ModelSpec spec = twhModelSpec(architecture, Preset::Small);
  auto single = createFingerModel(spec, 21);
  auto parted = createFingerModel(spec, 21);
  REQUIRE(allParameters(*single) == allParameters(*parted));
  TrainBatch batch;
  batch.batch = 8;
  batch.steps = 16;
  batch.history = single->historyFrames();
  batch.inputs = normalValues(batch.batch * (batch.history + batch.steps) * kInputDim, 1);
  batch.targets = normalValues(batch.batch * batch.steps * kOutputDim, 2);
  for (int step = 0; step < 3; ++step) {
    // The same draws of the VRNN's noise for both: libtorch's generator as it was before
    // the single-thread step, with the parted model's own Adam state.
    const std::string generator = single->optimizerState().random;
    TrainLoss one, two;
    {
      ComputeThreads threads(1);
      one = single->trainStep(batch, 0.5);
    }
    OptimizerState state = parted->optimizerState();
    state.random = generator;
    REQUIRE_FALSE(parted->restoreOptimizerState(state));
    {
      ComputeThreads threads(2);
      two = parted->trainStep(batch, 0.5);
    }
    CHECK(two.total == Approx(one.total).epsilon(1e-5));
    CHECK(two.mse == Approx(one.mse).epsilon(1e-5));
    CHECK(two.kl == Approx(one.kl).epsilon(1e-4).margin(1e-9));
  }
  // Adam's steps are about 1e-3 each; float sums in another order move them by far less.
  REQUIRE(allParameters(*single).size() == allParameters(*parted).size());
  CHECK(largestDifference(allParameters(*single), allParameters(*parted)) < 1e-5);
  CHECK(allParameters(*single) != allParameters(*createFingerModel(spec, 21)));
}
