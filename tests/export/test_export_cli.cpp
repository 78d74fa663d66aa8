#include "tests/app/TwhProcess.h"
#include "tests/export/ExportProbe.h"

namespace fs = std::filesystem;

namespace {

/// A 4-second demo take (BVH and WAV) and three other takes as models, made once per process.
struct DemoFolder : twh::test::TempDir {
  DemoFolder() : TempDir("export-cli") {
    REQUIRE(runTwh("demo " + path().string() + " --seconds 4 --takes 4 --seed 5").status == 0);
  }
  std::string take(int n = 1) const {
    return (path() / ("take" + std::to_string(n) + "_hasFingers_deep10" + std::to_string(n) +
                      "_scale_local.bvh"))
        .string();
  }
  std::string wav() const { return (path() / "take1_deep101.wav").string(); }
};

const DemoFolder& demo() {
  static const DemoFolder folder;
  return folder;
}

std::string exportArgs(const std::string& extra) {
  return "export --bvh " + demo().take() + " --wav " + demo().wav() + " " + extra;
}

} // namespace

TEST_CASE("twh export writes a clip with audio and reports it") {
  const fs::path out = demo().path() / "clip.mp4";
  const TwhRun run =
      runTwh(exportArgs("--size 640x360 --from 1 --to 2 --fps 15 --model " + demo().take(2) +
                        " --layout overlay --camera side --out " + out.string()));
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK_THAT(run.out, Catch::StartsWith("wrote " + out.string() +
                                        ": 15 frames, 1.000 s at 15 fps, 640x360, H.264 "
                                        "(libx264) + AAC, in "));
  const nlohmann::json streams = probeStreams(out);
  REQUIRE(streams.size() == 2);
  CHECK(streams[0]["nb_read_frames"] == "15");
}

TEST_CASE("twh export refuses bad options with clear errors and writes nothing") {
  const fs::path out = demo().path() / "refused.mp4";
  const std::string to = " --out " + out.string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--from 3 --to 5" + to,
       "twh: the range 3.000 s to 5.000 s is not within the take (0 to 4.000 s, start before end)"},
      {"--from 3 --to 2" + to, "start before end"},
      {"--codec vp9" + to, "twh: --codec expects h264 or mpeg4, not 'vp9'"},
      {"--size 320x180" + to,
       "twh: the size 320x180 is not an even size from 640x360 to 1920x1080"},
      {"--size 4000x2000" + to, "is not an even size from 640x360 to 1920x1080"},
      {"--size big" + to, "twh: --size expects WxH in whole pixels"},
      {"--fps 100" + to, "is not above 0 and at most the take's 90"},
      {"--layout side" + to, "twh: --layout expects single, overlay, grid or compare-hands"},
      {"--layout overlay" + to, "twh: the overlay layout needs at least one model"},
      {"--camera closeup" + to,
       "twh: --camera expects front, side, top, hands, left-hand, right-hand or follow"},
      {"", "twh: export needs either --out FILE.mp4 or --png-dir DIR"},
      {"--to 1 --out /nonexistent-folder/clip.mp4",
       "twh: /nonexistent-folder/clip.mp4: cannot write: No such file or directory"},
  };
  for (const auto& [args, message] : cases) {
    const TwhRun run = runTwh(exportArgs(args));
    INFO(args);
    CHECK(run.status == 2);
    CHECK_THAT(run.err, Catch::Contains(message));
  }
  CHECK_FALSE(fs::exists(out));
  const std::vector<std::pair<std::string, std::string>> more = {
      {"--burn-in labels" + to, "twh: --burn-in expects annotation, not 'labels'"},
      {"--burn-in annotation --no-burn-in" + to,
       "twh: give --burn-in annotation or --no-burn-in, not both"},
      {"--burn-in annotation" + to,
       "take1_hasFingers_deep101_scale_local.annotations.json: no such file; --burn-in "
       "annotation reads the take's annotations there"},
      {"--character " + std::string(TWH_TEST_DATA) + "/character/three-joint.gltf" + to,
       "three-joint.gltf: binds 0 of the skeleton's"},
  };
  for (const auto& [args, message] : more) {
    const TwhRun run = runTwh(exportArgs(args));
    INFO(args);
    CHECK(run.status == 2);
    CHECK_THAT(run.err, Catch::Contains(message));
  }
  CHECK_FALSE(fs::exists(out));
  const TwhRun missing = runTwh("export --bvh " + (demo().path() / "none.bvh").string() + to);
  CHECK(missing.status == 2);
  CHECK_THAT(missing.err, Catch::Contains("none.bvh"));
}

TEST_CASE("twh export burns in the labels of the take's annotations sidecar") {
  const fs::path take = demo().take(3);
  const fs::path sidecar = fs::path(take).replace_extension(".annotations.json");
  {
    std::ofstream file(sidecar);
    file << R"({"format": "twh-annotations", "version": 1, "tiers": [{"name": "gesture", )"
         << R"("intervals": [{"start_ms": 0, "end_ms": 2000, "label": "beat"}]}]})";
  }
  const fs::path out = demo().path() / "labelled";
  const TwhRun run = runTwh("export --bvh " + take.string() +
                            " --to 0.2 --fps 10 --burn-in annotation --png-dir " + out.string());
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(fs::exists(out / "frame_000001.png"));
  fs::remove(sidecar);
}

TEST_CASE("twh render and twh export draw a --character model on the take's skeleton") {
  const std::string data = std::string(TWH_TEST_DATA) + "/character/";
  const std::string input =
      "--bvh " + data + "three-joint.bvh --character " + data + "three-joint.gltf ";
  const fs::path png = demo().path() / "column.png";
  const TwhRun render =
      runTwh("render " + input + "--frame 1 --size 320x240 --no-floor --out " + png.string());
  INFO(render.err);
  REQUIRE(render.status == 0);
  CHECK(QImage(QString::fromStdString(png.string())).size() == QSize(320, 240));
  const fs::path mp4 = demo().path() / "column.mp4";
  const TwhRun clip = runTwh("export " + input + "--fps 90 --size 640x360 --out " + mp4.string());
  INFO(clip.err);
  REQUIRE(clip.status == 0);
  CHECK(probeStreams(mp4)[0]["nb_read_frames"] == "2"); // the BVH has 2 frames at 90 fps
}

TEST_CASE("twh export synthesises a model file's fingers with twh-ml and overlays them") {
  const fs::path out = demo().path() / "synthesised.mp4";
  const std::string model = std::string(TWH_RESOURCE_DIR) + "/models/tcn-small.twhm";
  const TwhRun run = runTwh(exportArgs("--size 640x360 --to 0.5 --layout overlay --model " + model +
                                       " --out " + out.string()));
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(probeStreams(out)[0]["nb_read_frames"] == "15");
  const TwhRun broken = runTwh(exportArgs("--to 0.5 --model " + demo().wav() + ".twhm --out " +
                                          (demo().path() / "none.mp4").string()));
  CHECK(broken.status == 2);
  CHECK_THAT(broken.err, Catch::Contains(".twhm: twh-ml synth failed on "));
  CHECK_FALSE(fs::exists(demo().path() / "none.mp4"));
}
