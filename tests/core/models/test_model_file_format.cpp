#include "core/models/ModelFileFormat.h"
#include "tests/core/models/TwhLayout.h"
#include "tests/support/MalformedCorpus.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

using namespace twh;
using namespace twh::test;
namespace fs = std::filesystem;

namespace {

ModelFileContents twoTensors() {
  ModelFileContents c;
  c.spec = twhModelSpec(Architecture::Vrnn, Preset::Small);
  c.axes.resize(twhLayout().distalCount());
  for (std::size_t i = 0; i < c.axes.size(); ++i)
    c.axes[i] = glm::normalize(glm::dvec3(0.3, -0.1 * double(i), 1.0));
  c.inputs.mean.assign(kInputDim, 0.125f);
  c.inputs.std.assign(kInputDim, 3.0f);
  c.outputs.mean.assign(kOutputDim, -1.5f);
  c.outputs.std.assign(kOutputDim, 0.75f);
  c.trainingJson = R"({"epochs":2,"loss":[0.5,0.25]})";
  const float values[] = {1.0f, -2.0f, 0.5f, 4.0f, 8.0f, -0.125f};
  c.data.assign(reinterpret_cast<const char*>(values), sizeof values);
  c.tensors = {{"w", {2, 2}, 0, 4}, {"b", {2}, 16, 2}};
  return c;
}

} // namespace

TEST_CASE("the demo models decode without libtorch and encode back to the same bytes") {
  for (const char* name : {"tcn", "lstm", "vrnn"}) {
    INFO(name);
    const fs::path path =
        fs::path(TWH_RESOURCE_DIR) / "models" / (std::string(name) + "-small.twhm");
    const std::string bytes = readText(path);
    auto contents = decodeModelFile(bytes, path.string());
    REQUIRE(contents.ok());
    CHECK(architectureName(contents->spec.architecture) == std::string(name));
    CHECK(contents->spec.preset == Preset::Small);
    CHECK_FALSE(contents->tensors.empty());
    CHECK(contents->tensors.back().offset + contents->tensors.back().count * 4 ==
          contents->data.size());
    CHECK(encodeModelFile(*contents) == bytes);
  }
}

TEST_CASE("encoded contents decode to the same contents; damage is refused") {
  const ModelFileContents original = twoTensors();
  const std::string bytes = encodeModelFile(original);
  auto decoded = decodeModelFile(bytes, "m.twhm");
  REQUIRE(decoded.ok());
  CHECK(decoded->spec.architecture == Architecture::Vrnn);
  CHECK(decoded->axes == original.axes);
  CHECK(decoded->inputs.std == original.inputs.std);
  CHECK(decoded->outputs.mean == original.outputs.mean);
  CHECK(decoded->trainingJson == original.trainingJson);
  CHECK(decoded->tensors == original.tensors);
  CHECK(decoded->data == original.data);
  std::string damaged = bytes;
  damaged[damaged.size() - 2] ^= 0x01;
  CHECK(decodeModelFile(damaged, "m.twhm").error().text() ==
        "m.twhm: model data checksum mismatch (damaged file)");
  CHECK(decodeModelFile(bytes.substr(0, bytes.size() - 1), "m.twhm").error().message ==
        "truncated or padded model file: 23 data bytes, header says 24");
  CHECK(readModelFile("/nonexistent/m.twhm").error().message == "cannot open model file");
}

TEST_CASE("the decoder refuses every file of the malformed model corpus with its message") {
  const int checked = test::checkMalformedCorpus(
      "model", ".twhm", [](const fs::path& file) { return test::errorText(readModelFile(file)); });
  CHECK(checked >= 18);
}
