// A model file's training summary is kept verbatim, so `twh-ml model` (what `twh model`
// runs) must describe a file whose summary fields have other types instead of aborting.
#include "core/models/ModelFileFormat.h"

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

TEST_CASE("twh-ml model describes a file whose training summary has fields of other types") {
  const fs::path demo = fs::path(TWH_RESOURCE_DIR) / "models" / "lstm-small.twhm";
  auto contents = twh::readModelFile(demo);
  REQUIRE(contents.ok());
  auto summary = nlohmann::ordered_json::parse(contents->trainingJson);
  summary["epochs"] = "thirty";
  summary["frames_train"] = 1e300;
  summary["best_validation_loss"] = nlohmann::ordered_json::array();
  contents->trainingJson = summary.dump();
  const fs::path file =
      fs::temp_directory_path() / ("twh-summary-" + std::to_string(::getpid()) + ".twhm");
  std::ofstream(file, std::ios::binary) << twh::encodeModelFile(*contents);

  const std::string command = std::string(TWH_BIN_DIR) + "/twh-ml model " + file.string();
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::string out;
  std::array<char, 4096> buffer{};
  while (std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe))
    out.append(buffer.data(), got);
  const int status = ::pclose(pipe);
  fs::remove(file);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK_THAT(out, Catch::Contains("architecture: lstm"));
  CHECK_THAT(out, Catch::Contains("training:     0 epochs on 6 takes (0 frames)"));
  CHECK_THAT(out, Catch::Contains("validation loss 0\n"));
}
