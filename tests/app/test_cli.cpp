#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs build/bin/twh with arguments (shell-quoted by the caller) and captures both streams.
Run twh(const std::string& args) {
  const fs::path errFile = fs::temp_directory_path() / ("twh-cli-err-" + std::to_string(::getpid()));
  const std::string command = std::string(TWH_BIN_DIR) + "/twh " + args + " 2>" + errFile.string();
  Run run;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 65536> buffer{};
  while (std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe)) run.out.append(buffer.data(), got);
  const int raw = ::pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream err(errFile);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  fs::remove(errFile);
  return run;
}

/// A folder with two 4-second demo takes, made once per test process and removed at exit.
struct DemoFolder {
  fs::path path = fs::temp_directory_path() / ("twh-cli-demo-" + std::to_string(::getpid()));
  DemoFolder() {
    fs::remove_all(path);
    const Run run = twh("demo " + path.string() + " --seconds 4 --takes 2 --seed 7");
    REQUIRE(run.status == 0);
  }
  ~DemoFolder() { fs::remove_all(path); }
};

const fs::path& demoDir() {
  static const DemoFolder folder;
  return folder.path;
}

std::string demoBvh() { return (demoDir() / "take1_hasFingers_deep101_scale_local.bvh").string(); }

} // namespace

TEST_CASE("twh info --json has exactly the documented keys and the take's facts") {
  const Run run = twh("info --json " + demoBvh());
  REQUIRE(run.status == 0);
  const auto info = nlohmann::ordered_json::parse(run.out);
  std::vector<std::string> keys;
  for (const auto& item : info.items()) keys.push_back(item.key());
  CHECK(keys == std::vector<std::string>{"joints", "channels", "frames", "fps", "duration_s", "has_fingers"});
  CHECK(info["joints"] == 83);
  CHECK(info["channels"] == 498);
  CHECK(info["frames"] == 360);
  CHECK(info["fps"] == 90.0);
  CHECK(info["duration_s"].get<double>() == Approx(4.0));
  CHECK(info["has_fingers"] == true);
}

TEST_CASE("twh info on a BVH from elsewhere, and on a broken one") {
  const Run wild = twh("info --json " + std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(wild.status == 0);
  CHECK(nlohmann::json::parse(wild.out)["has_fingers"] == false);
  CHECK_THAT(wild.err, Catch::Contains("warning:") && Catch::Contains("ignored"));
  const std::string broken = std::string(TWH_TEST_DATA) + "/malformed/bvh/too_few_values.bvh";
  const Run bad = twh("info " + broken);
  CHECK(bad.status == 2);
  CHECK(bad.out.empty());
  CHECK_THAT(bad.err, Catch::Contains(broken + ":20: expected 9 numbers, found 8"));
}

TEST_CASE("twh pose gives world positions by joint name; frames out of range are refused") {
  const Run run = twh("pose --json --frame 0 " + std::string(TWH_TEST_DATA) + "/bvh/cmu_style_xyz.bvh");
  REQUIRE(run.status == 0);
  const auto joints = nlohmann::json::parse(run.out)["joints"];
  REQUIRE(joints.size() == 4);
  CHECK(joints["Hips"][0].get<double>() == Approx(9.3722));
  CHECK(joints["Hips"][1].get<double>() == Approx(17.8693));
  const Run demo = twh("pose --json --frame 359 " + demoBvh());
  REQUIRE(demo.status == 0);
  const auto demoJoints = nlohmann::json::parse(demo.out)["joints"];
  CHECK(demoJoints.size() == 83);
  CHECK(demoJoints["b_head"][1].get<double>() > 140.0);  // a standing person, Y up, in cm
  const Run outside = twh("pose --frame 360 " + demoBvh());
  CHECK(outside.status == 2);
  CHECK_THAT(outside.err, Catch::Contains("--frame") && Catch::Contains("360 frames"));
  CHECK(twh("pose " + demoBvh()).status == 2);
}

TEST_CASE("twh scan pairs the demo takes and reports JSON") {
  const Run run = twh("scan --json " + demoDir().string());
  REQUIRE(run.status == 0);
  const auto scan = nlohmann::json::parse(run.out);
  REQUIRE(scan["takes"].size() == 2);
  CHECK(scan["takes"][0]["participants"][0]["wav"].get<std::string>().ends_with("take1_deep101.wav"));
  CHECK(scan["unpaired"].empty());
}

TEST_CASE("twh features writes the openSMILE columns for the demo voice") {
  const Run run = twh("features " + (demoDir() / "take1_deep101.wav").string() + " --rate 10");
  REQUIRE(run.status == 0);
  CHECK(run.out.rfind("frameTime,Loudness,alphaRatio,Loudness_sma3,alphaRatio_sma3\n", 0) == 0);
  CHECK(std::count(run.out.begin(), run.out.end(), '\n') == 1 + 40);
}

TEST_CASE("usage errors exit 2 and every command has --help") {
  CHECK(twh("").status == 2);
  CHECK(twh("frobnicate").status == 2);
  CHECK(twh("info --bogus x.bvh").status == 2);
  for (const char* command : {"info", "pose", "scan", "demo", "features", "bench"}) {
    INFO(command);
    const Run help = twh(std::string(command) + " --help");
    CHECK(help.status == 0);
    CHECK_THAT(help.out, Catch::Contains("usage: twh " + std::string(command)));
  }
}
