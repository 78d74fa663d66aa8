#include "tests/app/TwhProcess.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

/// A folder with two 4-second demo takes, made once per test process and removed at exit.
const fs::path& demoDir() {
  static const DemoTakesFolder folder("cli-demo", "--seconds 4 --takes 2 --seed 7");
  return folder.path();
}

std::string demoBvh() {
  return (demoDir() / "take1_hasFingers_deep101_scale_local.bvh").string();
}

} // namespace

TEST_CASE("twh info --json has exactly the documented keys and the take's facts") {
  const TwhRun run = runTwh("info --json " + demoBvh());
  REQUIRE(run.status == 0);
  const auto info = nlohmann::ordered_json::parse(run.out);
  std::vector<std::string> keys;
  for (const auto& item : info.items())
    keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"joints", "channels", "frames", "fps", "duration_s",
                                         "has_fingers", "finger_joints"});
  CHECK(info["joints"] == 83);
  CHECK(info["channels"] == 498);
  CHECK(info["frames"] == 360);
  CHECK(info["fps"] == 90.0);
  CHECK(info["duration_s"].get<double>() == Approx(4.0));
  CHECK(info["has_fingers"] == true);
  CHECK(info["finger_joints"] == 32);
}

TEST_CASE("twh info finds the fingers of other naming families") {
  const std::string families = std::string(TWH_TEST_DATA) + "/bvh/families/";
  const TwhRun biovision = runTwh("info " + families + "biovision.bvh");
  REQUIRE(biovision.status == 0);
  CHECK_THAT(biovision.out, Catch::Contains("has fingers: yes (30 finger joints, range"));
  const TwhRun mixamo = runTwh("info --json " + families + "mixamo.bvh");
  REQUIRE(mixamo.status == 0);
  CHECK(nlohmann::json::parse(mixamo.out)["finger_joints"] == 30);
  CHECK(nlohmann::json::parse(mixamo.out)["has_fingers"] == true);
}

TEST_CASE("twh skeleton --json has exactly the documented keys, and refuses a bad roles file") {
  const std::string families = std::string(TWH_TEST_DATA) + "/bvh/families/";
  const TwhRun run = runTwh("skeleton --json " + families + "cmu.bvh");
  REQUIRE(run.status == 0);
  const auto out = nlohmann::ordered_json::parse(run.out);
  std::vector<std::string> keys;
  for (const auto& item : out.items())
    keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"joints", "fingers", "up", "forward", "unit_cm", "floor"});
  REQUIRE(out["joints"].size() == 31);
  std::vector<std::string> jointKeys;
  for (const auto& item : out["joints"][0].items())
    jointKeys.push_back(item.key());
  CHECK(jointKeys ==
        std::vector<std::string>{"name", "role", "side", "finger", "segment", "source"});
  CHECK(out["joints"][1]["name"] == "LHipJoint");
  CHECK(out["joints"][1]["role"] == "helper");
  CHECK(out["joints"][1]["finger"].is_null());
  CHECK(out["fingers"]["left"] == 3);
  CHECK(out["up"] == nlohmann::json::array({0.0, 1.0, 0.0}));
  CHECK(out["unit_cm"].get<double>() == Approx(28.3 / 172.0).epsilon(0.05));
  CHECK(std::abs(out["floor"].get<double>()) < 0.1);

  // The printed JSON is a roles file: fed back, it gives the same roles, now from the file.
  const fs::path roles = fs::temp_directory_path() / "twh-cli-cmu.roles.json";
  std::ofstream(roles) << run.out;
  const TwhRun again = runTwh("skeleton --json " + families + "cmu.bvh --roles " + roles.string());
  REQUIRE(again.status == 0);
  const auto back = nlohmann::ordered_json::parse(again.out);
  for (std::size_t j = 0; j < back["joints"].size(); ++j) {
    CHECK(back["joints"][j]["role"] == out["joints"][j]["role"]);
    CHECK(back["joints"][j]["source"] == "file");
  }
  std::ofstream(roles, std::ios::trunc)
      << "{\n  \"joints\": [\n    {\"name\": \"Tail\", \"role\": \"other\"}\n  ]\n}\n";
  for (const char* command : {"skeleton", "info", "render --out /tmp/twh-never.png --bvh"}) {
    const TwhRun bad =
        runTwh(std::string(command) + " " + families + "cmu.bvh --roles " + roles.string());
    CHECK(bad.status == 2);
    CHECK_THAT(bad.err, Catch::Contains(roles.string() + ":3: the skeleton has no joint \"Tail\""));
  }
  fs::remove(roles);
}

TEST_CASE("twh info on a BVH from elsewhere, and on a broken one") {
  const TwhRun wild =
      runTwh("info --json " + std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(wild.status == 0);
  CHECK(nlohmann::json::parse(wild.out)["has_fingers"] == false);
  CHECK_THAT(wild.err, Catch::Contains("warning:") && Catch::Contains("ignored"));
  const std::string broken = std::string(TWH_TEST_DATA) + "/malformed/bvh/too_few_values.bvh";
  const TwhRun bad = runTwh("info " + broken);
  CHECK(bad.status == 2);
  CHECK(bad.out.empty());
  CHECK_THAT(bad.err, Catch::Contains(broken + ":20: expected 9 numbers, found 8"));
}

TEST_CASE("twh pose gives world positions by joint name; frames out of range are refused") {
  const TwhRun run =
      runTwh("pose --json --frame 0 " + std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(run.status == 0);
  const auto joints = nlohmann::json::parse(run.out)["joints"];
  REQUIRE(joints.size() == 4);
  CHECK(joints["Hips"][0].get<double>() == Approx(9.3722));
  CHECK(joints["Hips"][1].get<double>() == Approx(17.8693));
  const TwhRun demo = runTwh("pose --json --frame 359 " + demoBvh());
  REQUIRE(demo.status == 0);
  const auto demoJoints = nlohmann::json::parse(demo.out)["joints"];
  CHECK(demoJoints.size() == 83);
  CHECK(demoJoints["b_head"][1].get<double>() > 140.0); // a standing person, Y up, in cm
  const TwhRun outside = runTwh("pose --frame 360 " + demoBvh());
  CHECK(outside.status == 2);
  CHECK_THAT(outside.err, Catch::Contains("--frame") && Catch::Contains("360 frames"));
  CHECK(runTwh("pose " + demoBvh()).status == 2);
}

TEST_CASE("twh scan counts the finger joints of takes whose names say nothing of fingers") {
  const TwhRun run = runTwh("scan --json " + std::string(TWH_TEST_DATA) + "/bvh/families");
  REQUIRE(run.status == 0);
  const auto scan = nlohmann::json::parse(run.out);
  std::map<std::string, nlohmann::json> byName;
  for (const auto& take : scan["takes"])
    byName[take["name"]] = take["participants"][0];
  CHECK(byName["humanik"]["finger_joints"] == 38);
  CHECK(byName["humanik"]["fingers"].is_null()); // joints, but whether they move is not read
  CHECK(byName["no_left_hand"]["finger_joints"] == 15);
}

TEST_CASE("twh scan pairs the demo takes and reports JSON") {
  const TwhRun run = runTwh("scan --json " + demoDir().string());
  REQUIRE(run.status == 0);
  const auto scan = nlohmann::json::parse(run.out);
  REQUIRE(scan["takes"].size() == 2);
  CHECK(
      scan["takes"][0]["participants"][0]["wav"].get<std::string>().ends_with("take1_deep101.wav"));
  CHECK(scan["unpaired"].empty());
}

TEST_CASE("twh features writes the openSMILE columns for the demo voice") {
  const TwhRun run =
      runTwh("features " + (demoDir() / "take1_deep101.wav").string() + " --rate 10");
  REQUIRE(run.status == 0);
  CHECK(run.out.rfind("frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3\n", 0) == 0);
  CHECK(std::count(run.out.begin(), run.out.end(), '\n') == 1 + 40);
}

TEST_CASE("usage errors exit 2 and every command has --help") {
  CHECK(runTwh("").status == 2);
  CHECK(runTwh("frobnicate").status == 2);
  CHECK(runTwh("info --bogus x.bvh").status == 2);
  for (const char* command : {"info", "pose", "scan", "demo", "features", "bench"}) {
    INFO(command);
    const TwhRun help = runTwh(std::string(command) + " --help");
    CHECK(help.status == 0);
    CHECK_THAT(help.out, Catch::Contains("usage: twh " + std::string(command)));
  }
}

TEST_CASE("twh render places the two participants of a dyadic take apart") {
  const fs::path out = demoDir() / "dyad.png";
  const std::string second = (demoDir() / "take2_hasFingers_deep102_scale_local.bvh").string();
  const TwhRun pair = runTwh("render --bvh " + demoBvh() + " --bvh " + second +
                             " --size 64x36 --samples 0 --out " + out.string());
  REQUIRE(pair.status == 0);
  CHECK_THAT(pair.out, Catch::Contains("the second is placed 1.5 m in front of the first"));
  CHECK(fs::file_size(out) > 0);
  const TwhRun alone =
      runTwh("render --bvh " + demoBvh() + " --size 64x36 --samples 0 --out " + out.string());
  REQUIRE(alone.status == 0);
  CHECK_THAT(alone.out, !Catch::Contains("dyadic"));
}

TEST_CASE("twh bench render prints both frame rates with the single view last") {
  const TwhRun run = runTwh("bench render --frames 2 --samples 0");
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::Contains("\nrender fps 720p grid: "));
  const std::string last = run.out.substr(run.out.rfind('\n', run.out.size() - 2) + 1);
  REQUIRE(last.starts_with("render fps 720p single: "));
  CHECK(std::stod(last.substr(24)) > 0.0);
  CHECK(runTwh("bench render --frames 0").status == 2);
}
