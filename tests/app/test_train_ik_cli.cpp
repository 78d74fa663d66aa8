#include "tests/app/TwhProcess.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

TEST_CASE("twh train --ik-weight is recorded in the model file and refused off the TCN") {
  const fs::path root = fs::temp_directory_path() / ("twh-ik-cli-" + std::to_string(::getpid()));
  fs::remove_all(root);
  REQUIRE(runTwh("demo " + (root / "takes").string() + " --seconds 12 --takes 2 --seed 5").status ==
          0);
  const std::string data = " --data " + (root / "takes").string();
  const fs::path model = root / "tcn.twhm";
  const TwhRun train = runTwh("train --arch tcn" + data + " --out " + model.string() +
                              " --epochs 1 --threads 1 --ik-weight 0.25");
  INFO(train.err);
  REQUIRE(train.status == 0);
  const TwhRun info = runTwh("model " + model.string() + " --json");
  REQUIRE(info.status == 0);
  const auto training = nlohmann::json::parse(info.out)["training"];
  CHECK(training["ik_weight"] == 0.25);
  CHECK(training["fingertip_loss"]["weight"] == 0.25);
  CHECK(training["fingertip_loss"]["tip_offsets"].size() == 10);
  CHECK(training["fingertip_loss"]["joint_offsets"].size() == 32);

  // twh eval finds the baselines' training takes through the summary's data folder.
  const TwhRun eval = runTwh("eval --model " + model.string() + data + " --json");
  INFO(eval.err);
  CHECK(eval.status == 0);
  CHECK(eval.err.find("is also the baselines' training folder") != std::string::npos);
  CHECK(nlohmann::json::parse(eval.out)["train"] == fs::absolute(root / "takes").string());

  const TwhRun lstm = runTwh("train --arch lstm" + data + " --out " + (root / "x.twhm").string() +
                             " --ik-weight 1");
  CHECK(lstm.status == 2);
  CHECK(lstm.err.find("--ik-weight is for --arch tcn") != std::string::npos);
  CHECK(runTwh("train --arch tcn" + data + " --out x.twhm --ik-weight -1").status == 2);
  fs::remove_all(root);
}
