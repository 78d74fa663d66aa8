#include "app/export/BurnIn.h"
#include "app/export/ClipScenes.h"
#include "app/export/ExportSettings.h"
#include "core/motion/Resample.h"
#include "core/takes/DemoTakeGenerator.h"

#include <catch2/catch.hpp>

using namespace twh;
using namespace twh::exporter;

namespace {

/// A 4-second demo take with no audio, the first `models` extra demo motions as models.
ExportInput demoInput(std::size_t models = 0) {
  ExportInput input;
  input.takeName = "demo";
  input.take = generateDemoMotion({.seconds = 4.0, .seed = 3});
  for (std::size_t m = 0; m < models; ++m)
    input.models.push_back(
        {"model " + std::to_string(m), generateDemoMotion({.seconds = 4.0, .seed = 10 + m})});
  return input;
}

ExportSettings mp4Settings() {
  ExportSettings settings;
  settings.out = "clip.mp4";
  return settings;
}

/// The error text validateExport gives, or "" when it accepts the settings.
std::string refusal(const ExportInput& input, const ExportSettings& settings) {
  auto range = validateExport(input, settings);
  return range ? "" : range.error().text();
}

} // namespace

TEST_CASE("layout and codec names parse, anything else is refused") {
  CHECK(parseExportLayout("single") == ExportLayout::Single);
  CHECK(parseExportLayout("overlay") == ExportLayout::Overlay);
  CHECK(parseExportLayout("grid") == ExportLayout::Grid);
  CHECK_FALSE(parseExportLayout("side"));
  CHECK(parseVideoCodec("h264") == VideoCodec::H264);
  CHECK(parseVideoCodec("mpeg4") == VideoCodec::Mpeg4);
  CHECK_FALSE(parseVideoCodec("vp9"));
  CHECK_FALSE(parseVideoCodec("H264"));
}

TEST_CASE("the clip has floor(duration x fps) frames from the range's start") {
  const ExportInput input = demoInput();
  ExportSettings settings = mp4Settings();
  settings.from = 0.5;
  settings.to = 3.5;
  auto range = validateExport(input, settings);
  REQUIRE(range.ok());
  CHECK(range->frames == 90);
  CHECK(range->timeOf(0) == 0.5);
  CHECK(range->timeOf(30) == Approx(1.5));
  settings.fps = 24;
  settings.to = std::nullopt; // to the end: 3.5 s
  range = validateExport(input, settings);
  REQUIRE(range.ok());
  CHECK(range->frames == 84);
  settings.fps = 90; // the take's own rate
  CHECK(validateExport(input, settings).ok());
}

TEST_CASE("every bad setting is refused with what it accepts") {
  const ExportInput input = demoInput();
  ExportSettings settings = mp4Settings();
  settings.to = 4.5;
  CHECK_THAT(refusal(input, settings), Catch::Contains("is not within the take (0 to 4.000 s"));
  settings.to = 2.0;
  settings.from = 2.0;
  CHECK_THAT(refusal(input, settings), Catch::Contains("start before end"));
  settings.from = -1.0;
  CHECK_THAT(refusal(input, settings), Catch::Contains("not within the take"));
  settings = mp4Settings();
  settings.from = 1.0;
  settings.to = 1.01;
  CHECK_THAT(refusal(input, settings), Catch::Contains("shorter than one frame"));

  for (auto [w, h] : {std::pair{320, 180}, {2560, 1440}, {641, 360}, {640, 361}, {1920, 1200}}) {
    settings = mp4Settings();
    settings.width = w, settings.height = h;
    CHECK_THAT(refusal(input, settings),
               Catch::Contains("is not an even size from 640x360 to 1920x1080"));
  }
  settings = mp4Settings();
  settings.fps = 120;
  CHECK_THAT(refusal(input, settings), Catch::Contains("at most the take's 90"));
  settings.fps = 0;
  CHECK_THAT(refusal(input, settings), Catch::Contains("not above 0"));
  settings = mp4Settings();
  settings.crf = 52;
  CHECK_THAT(refusal(input, settings), Catch::Contains("CRF 52 is not from 0 to 51"));
  settings = mp4Settings();
  settings.pngDir = "frames";
  CHECK_THAT(refusal(input, settings), Catch::Contains("either an MP4 file or a PNG folder"));
  settings.out.clear();
  settings.pngDir.clear();
  CHECK_THAT(refusal(input, settings), Catch::Contains("either an MP4 file or a PNG folder"));
  settings = mp4Settings();
  settings.layout = ExportLayout::Overlay;
  CHECK_THAT(refusal(input, settings), Catch::Contains("overlay layout needs at least one model"));
  CHECK(refusal(demoInput(1), settings).empty());
  CHECK_THAT(refusal(demoInput(4), mp4Settings()), Catch::Contains("4 models were given"));
}

TEST_CASE("a model of another skeleton is refused by name") {
  ExportInput input = demoInput(1);
  input.models[0].motion.skeleton.names[5] = "renamed";
  CHECK(refusal(input, mp4Settings()) == "model 0: its joints differ from the take's");
}

TEST_CASE("clip motion is the take slerped at each output frame's time") {
  const ExportInput input = demoInput();
  ExportSettings settings = mp4Settings();
  settings.from = 1.0 / 180.0; // halfway between captured frames 0 and 1
  settings.to = 1.0;
  settings.fps = 45;
  auto range = validateExport(input, settings);
  REQUIRE(range.ok());
  const Motion clip = sampleClip(input.take, *range);
  REQUIRE(clip.frameCount == range->frames);
  CHECK(clip.fps() == 45);
  const Motion fine = resampleMotion(input.take, 180); // frame 1 is at 1/180 s, frame 5 at 1/36 s
  for (std::size_t c = 0; c < clip.skeleton.channelCount; ++c) {
    CHECK(clip.frame(0)[c] == Approx(fine.frame(1)[c]).margin(1e-9));
    CHECK(clip.frame(1)[c] == Approx(fine.frame(5)[c]).margin(1e-9));
  }
  std::size_t moving = 0;
  while (moving < clip.skeleton.channelCount &&
         input.take.frame(0)[moving] == input.take.frame(1)[moving])
    ++moving;
  REQUIRE(moving < clip.skeleton.channelCount);
  CHECK(clip.frame(0)[moving] != input.take.frame(0)[moving]);
  CHECK(clip.frame(0)[moving] != input.take.frame(1)[moving]);
}

TEST_CASE("time codes are hours, minutes, seconds and milliseconds") {
  CHECK(formatTimeCode(0.0) == "00:00:00.000");
  CHECK(formatTimeCode(83.4567) == "00:01:23.457");
  CHECK(formatTimeCode(3600.0 + 61.0) == "01:01:01.000");
  CHECK(formatTimeCode(-2.0) == "00:00:00.000");
}

TEST_CASE("the annotation burn-in shows each tier's label at the frame's time") {
  AnnotationDocument annotations;
  Tier gesture{"gesture", "", std::nullopt, {{1000, 2000, "beat", ""}, {2000, 2500, "", ""}}};
  Tier speech{"speech", "", std::nullopt, {{0, 1500, "yes", ""}}};
  REQUIRE(annotations.addTier(gesture).ok());
  REQUIRE(annotations.addTier(speech).ok());
  CHECK(annotationLines(annotations, 0.5) == std::vector<std::string>{"gesture: -", "speech: yes"});
  CHECK(annotationLines(annotations, 1.2) ==
        std::vector<std::string>{"gesture: beat", "speech: yes"});
  CHECK(annotationLines(annotations, 2.2) == std::vector<std::string>{"gesture: -", "speech: -"});
  CHECK(annotationLines(AnnotationDocument{}, 1.0).empty());

  ExportInput input = demoInput();
  ExportSettings settings = mp4Settings();
  settings.burnInAnnotations = true;
  CHECK(refusal(input, settings) == "the annotation burn-in needs the take's annotations");
  input.annotations = annotations;
  CHECK(refusal(input, settings).empty());
}
