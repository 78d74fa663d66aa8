#include "core/models/FingerModel.h"
#include "tests/core/models/TestValues.h"
#include "tests/core/models/TwhLayout.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

using namespace twh;
using namespace twh::test;

namespace {

std::vector<float> randomInputs(std::size_t frames, std::uint32_t seed) {
  return normalValues(frames * kInputDim, seed);
}

std::size_t linear(std::size_t in, std::size_t out) {
  return in * out + out;
}
std::size_t conv(std::size_t in, std::size_t out, std::size_t kernel) {
  return in * out * kernel + out;
}
std::size_t lstm(std::size_t in, std::size_t hidden, std::size_t biases) {
  return 4 * hidden * (in + hidden) + biases * 4 * hidden;
}

std::size_t expectedParameters(Architecture arch, Preset preset) {
  const ModelSizes s = twhModelSpec(arch, preset).sizes;
  const std::size_t h = std::size_t(s.hidden), r = std::size_t(s.recurrent),
                    z = std::size_t(s.latent);
  switch (arch) {
  case Architecture::Tcn:
    return conv(184, h, 25) + 2 * conv(h, h, 2) + conv(h, h, 1) + conv(h, 136, 1);
  case Architecture::Lstm:
    return linear(184, h) + linear(h, h) + lstm(h, r, 2) + linear(r, h) + linear(h, 136);
  case Architecture::Vrnn:
    return linear(r + 184, h) + linear(h, h) + linear(h, 2 * z) + linear(r + 184 + 136, h) +
           linear(h, h) + linear(h, 2 * z) + linear(r + 184 + z, h) + linear(h, h) +
           linear(h, 136) + lstm(184 + 136 + z, r, 1) + 2 * lstm(r, r, 1);
  }
  return 0;
}

} // namespace

TEST_CASE("parameter counts follow the presets") {
  for (Architecture arch : {Architecture::Tcn, Architecture::Lstm, Architecture::Vrnn})
    for (Preset preset : {Preset::Paper, Preset::Small}) {
      auto model = createFingerModel(twhModelSpec(arch, preset), 1);
      INFO(architectureName(arch) << " " << presetName(preset));
      CHECK(model->parameterCount() == expectedParameters(arch, preset));
    }
  // The paper's models are about 30M parameters.
  CHECK(createFingerModel(twhModelSpec(Architecture::Tcn, Preset::Paper), 1)->parameterCount() ==
        29480136);
  CHECK(createFingerModel(twhModelSpec(Architecture::Lstm, Preset::Paper), 1)->parameterCount() ==
        4743336);
  CHECK(createFingerModel(twhModelSpec(Architecture::Vrnn, Preset::Paper), 1)->parameterCount() ==
        37126136);
}

TEST_CASE("each model maps a whole take to one output frame per input frame") {
  const std::vector<float> inputs = randomInputs(130, 3);
  for (Architecture arch : {Architecture::Tcn, Architecture::Lstm, Architecture::Vrnn}) {
    auto model = createFingerModel(twhModelSpec(arch, Preset::Small), 1);
    const std::vector<float> out = model->synthesize(inputs, 130, 5);
    INFO(architectureName(arch));
    REQUIRE(out.size() == 130 * 136);
    CHECK(std::all_of(out.begin(), out.end(), [](float v) { return std::isfinite(v); }));
  }
}

TEST_CASE("the TCN sees exactly the previous 100 frames") {
  auto model = createFingerModel(twhModelSpec(Architecture::Tcn, Preset::Small), 2);
  CHECK(model->historyFrames() == 99);
  std::vector<float> inputs = randomInputs(260, 4);
  const std::vector<float> before = model->synthesize(inputs, 260, 0);
  for (std::size_t i = 0; i < 184; ++i)
    inputs[40 * 184 + i] += 3.0f;
  const std::vector<float> after = model->synthesize(inputs, 260, 0);
  auto frameChanged = [&](std::size_t f) {
    for (std::size_t i = 0; i < 136; ++i)
      if (before[f * 136 + i] != after[f * 136 + i]) return true;
    return false;
  };
  for (std::size_t f = 0; f < 40; ++f)
    CHECK_FALSE(frameChanged(f));
  CHECK(frameChanged(40));
  CHECK(frameChanged(139));
  for (std::size_t f = 140; f < 260; ++f)
    CHECK_FALSE(frameChanged(f));
}

TEST_CASE("the same seed gives the same model and the same VRNN samples") {
  const std::vector<float> inputs = randomInputs(40, 5);
  auto a = createFingerModel(twhModelSpec(Architecture::Vrnn, Preset::Small), 9);
  auto b = createFingerModel(twhModelSpec(Architecture::Vrnn, Preset::Small), 9);
  auto c = createFingerModel(twhModelSpec(Architecture::Vrnn, Preset::Small), 10);
  CHECK(a->synthesize(inputs, 40, 1) == b->synthesize(inputs, 40, 1));
  CHECK(a->synthesize(inputs, 40, 1) == a->synthesize(inputs, 40, 1));
  CHECK(a->synthesize(inputs, 40, 1) != a->synthesize(inputs, 40, 2));
  CHECK(a->synthesize(inputs, 40, 1) != c->synthesize(inputs, 40, 1));
}

TEST_CASE("the VRNN samples a long take in segments as it does frame after frame") {
  // 600 frames of the small preset: 18 segments of 32 frames, each after a warm-up of 32
  // (one training window), the last one padded with zeros past the end of the take.
  const std::vector<float> inputs = randomInputs(600, 6);
  auto model = createFingerModel(twhModelSpec(Architecture::Vrnn, Preset::Small), 3);
  const std::vector<float> segmented = model->synthesize(inputs, 600, 7);
  CHECK(model->synthesize(inputs, 600, 7) == segmented);
  model->setExactRecurrence(true);
  const std::vector<float> exact = model->synthesize(inputs, 600, 7);
  const std::vector<float> otherSeed = model->synthesize(inputs, 600, 8);
  REQUIRE(segmented.size() == exact.size());
  // Each frame keeps its noise and at least a training window of context: the outputs agree
  // far closer than two samples of the same take do.
  const double spread = largestDifference(exact, otherSeed);
  CHECK(spread > 0.1);
  CHECK(largestDifference(segmented, exact) < 1e-3 * spread);
}

TEST_CASE("the VRNN samples a take too short for a segment batch frame after frame") {
  const std::vector<float> inputs = randomInputs(150, 7);
  auto model = createFingerModel(twhModelSpec(Architecture::Vrnn, Preset::Small), 4);
  const std::vector<float> segmented = model->synthesize(inputs, 150, 2);
  model->setExactRecurrence(true);
  CHECK(model->synthesize(inputs, 150, 2) == segmented);
}
