#include "core/models/ModelFile.h"
#include "tests/core/models/TwhLayout.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <random>

using namespace twh;
using namespace twh::test;
namespace fs = std::filesystem;

namespace {

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() / ("twh-test-" + std::to_string(::getpid()) + "-" + name);
}

FingerSynthesizer smallSynthesizer(Architecture arch) {
  FingerSynthesizer s;
  s.model = createFingerModel(twhModelSpec(arch, Preset::Small), 3);
  s.axes.resize(twhLayout().distalCount());
  for (std::size_t i = 0; i < s.axes.size(); ++i)
    s.axes[i] = glm::normalize(glm::dvec3(0.1 * double(i), 0.2, 1.0));
  s.inputs.mean.assign(kInputDim, 0.5f);
  s.inputs.std.assign(kInputDim, 2.0f);
  s.outputs.mean.assign(kOutputDim, -0.25f);
  s.outputs.std.assign(kOutputDim, 0.5f);
  s.trainingJson = R"({"epochs":3})";
  return s;
}

std::vector<float> inputs(std::size_t frames) {
  std::mt19937 random(1);
  std::normal_distribution<float> normal;
  std::vector<float> out(frames * kInputDim);
  for (float& v : out)
    v = normal(random);
  return out;
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

} // namespace

TEST_CASE("a saved model loads with identical outputs and metadata") {
  for (Architecture arch : {Architecture::Tcn, Architecture::Lstm, Architecture::Vrnn}) {
    INFO(architectureName(arch));
    FingerSynthesizer original = smallSynthesizer(arch);
    const fs::path path = tempFile(std::string(architectureName(arch)) + ".twhm");
    REQUIRE(saveModelFile(path, original).ok());
    auto loaded = loadModelFile(path);
    REQUIRE(loaded.ok());
    CHECK(loaded->model->spec().architecture == arch);
    CHECK(loaded->axes == original.axes);
    CHECK(loaded->inputs.mean == original.inputs.mean);
    CHECK(loaded->outputs.std == original.outputs.std);
    CHECK(loaded->trainingJson == R"({"epochs":3})");
    const auto x = inputs(50);
    CHECK(loaded->model->synthesize(x, 50, 4) == original.model->synthesize(x, 50, 4));
    fs::remove(path);
  }
}

TEST_CASE("bad model files are refused with a clear message") {
  FingerSynthesizer original = smallSynthesizer(Architecture::Lstm);
  const fs::path path = tempFile("good.twhm");
  REQUIRE(saveModelFile(path, original).ok());
  const std::string good = test::readText(path);
  const fs::path bad = tempFile("bad.twhm");
  auto refusal = [&](const std::string& bytes) {
    writeBytes(bad, bytes);
    auto loaded = loadModelFile(bad);
    REQUIRE_FALSE(loaded.ok());
    CHECK(loaded.error().file == bad.string());
    return loaded.error().message;
  };
  CHECK(refusal("") == "not a TWH model file (bad magic)");
  CHECK(refusal("PK\x03\x04 a zip, maybe a TorchScript archive") ==
        "not a TWH model file (bad magic)");
  std::string future = good;
  future[8] = 3;
  CHECK(refusal(future) ==
        "model file version 3 is newer than this build reads (2); update TWH Studio");
  std::string old = good;
  old[8] = 0;
  CHECK(refusal(old) == "model file version 0 is not supported (expected 1 to 2)");
  CHECK(refusal(good.substr(0, 30)) == "truncated model file (header)");
  CHECK(refusal(good.substr(0, good.size() - 10)).starts_with("truncated or padded model file"));
  std::string damaged = good;
  damaged[damaged.size() - 3] ^= 0x40;
  CHECK(refusal(damaged) == "model data checksum mismatch (damaged file)");
  std::string otherPreset = good;
  const auto at = otherPreset.find("\"preset\":\"small\"");
  REQUIRE(at != std::string::npos);
  otherPreset.replace(at, 16, "\"preset\":\"paper\"");
  CHECK(refusal(otherPreset) == "sizes do not match the paper preset of lstm");
  std::string otherArch = good;
  otherArch.replace(otherArch.find("\"architecture\":\"lstm\""), 21, "\"architecture\":\"gru!\"");
  CHECK(refusal(otherArch) == "unknown architecture 'gru!'");
  std::string otherLayout = good;
  otherLayout.replace(otherLayout.find("\"b_l_index2.angle\""), 18, "\"b_l_index9.angle\"");
  CHECK(refusal(otherLayout) == "output layout differs from the skeleton's");
  std::string badJson = good;
  badJson[20] = '[';
  CHECK(refusal(badJson) == "model header is not valid JSON");
  CHECK(loadModelFile(tempFile("missing.twhm")).error().message == "cannot open model file");
  fs::remove(path);
  fs::remove(bad);
}
