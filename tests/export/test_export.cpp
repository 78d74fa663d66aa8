#include "app/export/ClipExporter.h"
#include "app/export/Mp4Writer.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/OffscreenRenderer.h"
#include "tests/export/ExportProbe.h"

#include <QColor>
#include <QGuiApplication>
#include <fstream>
#include <iterator>

using namespace twh;
using namespace twh::exporter;
namespace fs = std::filesystem;

namespace {

/// The Qt application and one offscreen renderer for the whole test process.
struct Gl {
  int argc = 1;
  char name[16] = "test_export";
  char* argv[2] = {name, nullptr};
  QGuiApplication application{argc, argv};
  std::unique_ptr<render::OffscreenRenderer> renderer =
      render::OffscreenRenderer::create(4).value();
};

render::OffscreenRenderer& renderer() {
  static Gl gl;
  return *gl.renderer;
}

/// The folder of this process's outputs, removed at exit.
const twh::test::TempDir& scratch() {
  static const twh::test::TempDir folder("export");
  return folder;
}

/// A 5-second demo take with its voice, and up to three other demo motions as models.
ExportInput demoInput(std::size_t models = 0) {
  DemoTake take = generateDemoTake({.seconds = 5.0, .seed = 1});
  ExportInput input;
  input.takeName = "take1_demo";
  input.take = std::move(take.motion);
  input.roles = inferJointRoles(input.take.skeleton);
  input.floor = groundHeight(input.take, input.roles);
  input.audio = std::move(take.voice);
  for (std::size_t m = 0; m < models; ++m)
    input.models.push_back(
        {"model " + std::to_string(m + 1), generateDemoMotion({.seconds = 5.0, .seed = 2 + m})});
  return input;
}

ExportSettings smallClip(double from, double to, const std::string& out) {
  ExportSettings settings;
  settings.from = from;
  settings.to = to;
  settings.width = 640;
  settings.height = 360;
  settings.out = scratch().path() / out;
  return settings;
}

double number(const nlohmann::json& value) {
  return value.is_string() ? std::stod(value.get<std::string>()) : value.get<double>();
}

} // namespace

TEST_CASE("3 s of a take export as one H.264 stream of 90 frames and AAC of the same length") {
  const ExportInput input = demoInput();
  const ExportSettings settings = smallClip(1.0, 4.0, "take.mp4");
  std::size_t lastProgress = 0;
  ExportControl control;
  control.progress = [&](std::size_t done, std::size_t total) {
    CHECK(done == lastProgress + 1);
    CHECK(total == 90);
    lastProgress = done;
  };
  auto summary = exportClip(input, settings, renderer(), control);
  REQUIRE(summary.ok());
  CHECK(lastProgress == 90);
  CHECK(summary->encoding == "H.264 (libx264) + AAC");

  const nlohmann::json streams = probeStreams(settings.out);
  REQUIRE(streams.size() == 2);
  const nlohmann::json& video = streams[0]["codec_type"] == "video" ? streams[0] : streams[1];
  const nlohmann::json& audio = streams[0]["codec_type"] == "video" ? streams[1] : streams[0];
  CHECK(video["codec_name"] == "h264");
  CHECK(video["pix_fmt"] == "yuv420p");
  CHECK(video["width"] == 640);
  CHECK(video["height"] == 360);
  CHECK(video["avg_frame_rate"] == "30/1");
  CHECK(video["nb_read_frames"] == "90");
  CHECK(audio["codec_name"] == "aac");
  CHECK(audio["sample_rate"] == "16000");
  const double videoSeconds = number(video["duration"]);
  CHECK(videoSeconds == Approx(3.0).margin(1e-3));
  CHECK(std::abs(number(audio["duration"]) - videoSeconds) <= 1.0 / 30.0);

  std::ifstream file(settings.out, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(file), {}};
  CHECK(bytes.find("moov") < bytes.find("mdat")); // +faststart

  const QImage frame = decodeFrame(settings.out, 1.5);
  REQUIRE(frame.size() == QSize(640, 360));
  CHECK(colouredShare(frame, QRect(240, 60, 160, 240)) > 0.15);
  CHECK(colouredShare(frame, QRect(0, 0, 120, 120)) == 0.0);
}

TEST_CASE("a grid of the take and three models has four non-empty panes") {
  const ExportInput input = demoInput(3);
  ExportSettings settings = smallClip(2.0, 2.5, "grid.mp4");
  settings.layout = ExportLayout::Grid;
  auto summary = exportClip(input, settings, renderer());
  REQUIRE(summary.ok());
  CHECK(summary->range.frames == 15);
  const QImage frame = decodeFrame(settings.out, 0.25);
  for (const QRect pane : {QRect(0, 0, 319, 179), QRect(321, 0, 319, 179), QRect(0, 181, 319, 179),
                           QRect(321, 181, 319, 179)})
    CHECK(colouredShare(frame, pane) > 0.03);
}

TEST_CASE("an overlay draws each model's hands over the take") {
  const ExportInput input = demoInput(2);
  ExportSettings settings = smallClip(2.0, 2.2, "overlay.mp4");
  settings.layout = ExportLayout::Overlay;
  settings.camera = render::CameraPreset::Hands;
  REQUIRE(exportClip(input, settings, renderer()).ok());
  const QImage frame = decodeFrame(settings.out, 0.1);
  // The first model's ghost colour, vermillion, over the skin: red well above green and blue.
  long vermillion = 0;
  for (int y = 0; y < frame.height(); ++y)
    for (int x = 0; x < frame.width(); ++x) {
      const QRgb p = frame.pixel(x, y);
      vermillion += qRed(p) > qGreen(p) + 70 && qGreen(p) > qBlue(p) + 10;
    }
  CHECK(vermillion > 200);
}

TEST_CASE("compare-hands shows both hands of the take and of a model, which differ where the "
          "fingers do") {
  ExportInput input = demoInput();
  // The model: the take with straight fingers (every finger rotation zero), arms as captured.
  Motion model = input.take;
  for (int joint : input.roles.fingerJoints()) {
    const JointChannels& channels = model.skeleton.channels[std::size_t(joint)];
    for (std::uint8_t c = 0; c < channels.count; ++c)
      if (channels.types[c] >= ChannelType::Xrotation)
        for (std::size_t f = 0; f < model.frameCount; ++f)
          model.frame(f)[channels.first + c] = 0.0;
  }
  input.models.push_back({"straight", std::move(model)});
  ExportSettings settings = smallClip(2.0, 2.2, "compare-hands.mp4");
  settings.layout = ExportLayout::CompareHands;
  settings.burnIn = false;
  REQUIRE(exportClip(input, settings, renderer()).ok());
  const QImage frame = decodeFrame(settings.out, 0.1);
  // Two panes side by side, each split in a right-hand and a left-hand half: a hand in each.
  const QRect quarters[] = {
      {0, 0, 159, 360}, {160, 0, 159, 360}, {321, 0, 159, 360}, {481, 0, 159, 360}};
  for (const QRect& quarter : quarters)
    CHECK(colouredShare(frame, quarter) > 0.06);
  long differing = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 319; ++x) {
      const QRgb a = frame.pixel(x, y), b = frame.pixel(x + 321, y);
      differing += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) > 60;
    }
  CHECK(differing > 2000); // straight fingers against curled ones, and the faint captured hand
}

TEST_CASE("the hands inset puts both hands in the corner of a body view") {
  const ExportInput input = demoInput();
  ExportSettings plain = smallClip(2.0, 2.2, "no-inset.mp4");
  plain.burnIn = false;
  ExportSettings inset = plain;
  inset.out = scratch().path() / "inset.mp4";
  inset.handsInset = true;
  REQUIRE(exportClip(input, plain, renderer()).ok());
  REQUIRE(exportClip(input, inset, renderer()).ok());
  const QImage without = decodeFrame(plain.out, 0.1);
  const QImage with = decodeFrame(inset.out, 0.1);
  // The inset: the bottom right third; the floor there before, hands now.
  const QRect corner(640 - 217, 360 - 122, 217, 122);
  CHECK(colouredShare(without, corner) < 0.02);
  CHECK(colouredShare(with, corner) > 0.08);
  // Outside it the picture is the same.
  CHECK(colouredShare(with, QRect(240, 60, 160, 150)) ==
        Approx(colouredShare(without, QRect(240, 60, 160, 150))).margin(0.01));
}

TEST_CASE("cancelling an export leaves nothing behind") {
  const ExportInput input = demoInput();
  fs::create_directories(scratch().path() / "cancel");
  const ExportSettings settings = smallClip(0.0, 3.0, "cancel/clip.mp4");
  std::atomic<bool> cancel{false};
  ExportControl control;
  control.cancel = &cancel;
  control.progress = [&](std::size_t done, std::size_t) { cancel = done >= 5; };
  auto summary = exportClip(input, settings, renderer(), control);
  REQUIRE_FALSE(summary.ok());
  CHECK(summary.error().text() == kExportCancelled);
  CHECK(fs::is_empty(scratch().path() / "cancel"));
}

TEST_CASE("MPEG-4 part 2 is the other codec") {
  const ExportInput input = demoInput();
  ExportSettings settings = smallClip(0.0, 1.0, "mpeg4.mp4");
  settings.codec = VideoCodec::Mpeg4;
  settings.fps = 25;
  auto summary = exportClip(input, settings, renderer());
  REQUIRE(summary.ok());
  CHECK(summary->encoding == "MPEG-4 part 2 + AAC");
  const nlohmann::json streams = probeStreams(settings.out);
  REQUIRE(streams.size() == 2);
  CHECK(streams[0]["codec_name"] == "mpeg4");
  CHECK(streams[0]["nb_read_frames"] == "25");
}

TEST_CASE("a PNG sequence has one image per frame and the cut audio") {
  const ExportInput input = demoInput();
  ExportSettings settings = smallClip(1.0, 1.5, "");
  settings.out.clear();
  settings.pngDir = scratch().path() / "frames";
  settings.fps = 10;
  REQUIRE(exportClip(input, settings, renderer()).ok());
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(settings.pngDir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"audio.wav", "frame_000000.png", "frame_000001.png",
                                          "frame_000002.png", "frame_000003.png",
                                          "frame_000004.png"});
  const QImage first(QString::fromStdString((settings.pngDir / "frame_000000.png").string()));
  CHECK(first.size() == QSize(640, 360));
  auto audio = readAudio(settings.pngDir / "audio.wav");
  REQUIRE(audio.ok());
  CHECK(audio->samples.size() == 8000); // 0.5 s at 16 kHz
  const std::vector<float> expected(input.audio->samples.begin() + 16000,
                                    input.audio->samples.begin() + 24000);
  for (std::size_t i = 0; i < expected.size(); i += 997)
    CHECK(audio->samples[i] == Approx(expected[i]).margin(1.0 / 32767));
  settings.pngDir = scratch().path() / "frames";
  auto again = exportClip(input, settings, renderer());
  REQUIRE_FALSE(again.ok());
  CHECK_THAT(again.error().text(), Catch::Contains("already exists"));
}

TEST_CASE("an unwritable output is refused naming it, before anything is rendered") {
  const ExportInput input = demoInput();
  const ExportSettings settings = smallClip(0.0, 1.0, "missing-folder/clip.mp4");
  std::size_t frames = 0;
  ExportControl control;
  control.progress = [&](std::size_t, std::size_t) { ++frames; };
  auto summary = exportClip(input, settings, renderer(), control);
  REQUIRE_FALSE(summary.ok());
  CHECK(summary.error().text() ==
        settings.out.string() + ": cannot write: No such file or directory");
  CHECK(frames == 0);
}

TEST_CASE("annotation labels are burnt in at the top right, and only when asked for") {
  ExportInput input = demoInput();
  AnnotationDocument annotations;
  REQUIRE(annotations.addTier({"gesture", "", std::nullopt, {{0, 5000, "beat", ""}}}).ok());
  input.annotations = annotations;
  ExportSettings settings = smallClip(1.0, 1.1, "");
  settings.out.clear();
  settings.fps = 10;
  settings.pngDir = scratch().path() / "plain";
  REQUIRE(exportClip(input, settings, renderer()).ok());
  settings.burnInAnnotations = true;
  settings.pngDir = scratch().path() / "labelled";
  REQUIRE(exportClip(input, settings, renderer()).ok());
  const QImage plain(
      QString::fromStdString((scratch().path() / "plain/frame_000000.png").string()));
  const QImage labelled(
      QString::fromStdString((scratch().path() / "labelled/frame_000000.png").string()));
  REQUIRE(plain.size() == labelled.size());
  int topRight = 0, elsewhere = 0;
  for (int y = 0; y < plain.height(); ++y)
    for (int x = 0; x < plain.width(); ++x)
      (y < plain.height() / 4 && x >= plain.width() * 2 / 3 ? topRight : elsewhere) +=
          plain.pixel(x, y) != labelled.pixel(x, y);
  CHECK(topRight > 200);
  CHECK(elsewhere == 0);
}

TEST_CASE("an MP4 decodes to the colours it was given") {
  // Saturated patches through YUV 4:2:0 and back: a matrix other than the one the stream
  // declares moves them by tens of levels.
  const std::array<QColor, 6> colours = {QColor(220, 30, 30),  QColor(30, 200, 40),
                                         QColor(40, 60, 230),  QColor(230, 40, 210),
                                         QColor(240, 140, 30), QColor(128, 128, 128)};
  QImage frame(384, 64, QImage::Format_RGBX8888);
  for (std::size_t i = 0; i < colours.size(); ++i)
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x)
        frame.setPixelColor(int(i) * 64 + x, y, colours[i]);
  const fs::path out = scratch().path() / "patches.mp4";
  auto writer = Mp4Writer::open(out, {384, 64, 10.0, VideoCodec::H264, 8}, std::nullopt);
  REQUIRE(writer.ok());
  for (int i = 0; i < 3; ++i)
    REQUIRE(writer.value()->write(frame).ok());
  REQUIRE(writer.value()->finish().ok());
  const QImage decoded = decodeFrame(out, 0.1);
  REQUIRE(decoded.size() == frame.size());
  for (std::size_t i = 0; i < colours.size(); ++i) {
    const QColor got = decoded.pixelColor(int(i) * 64 + 32, 32);
    INFO("patch " << i << ": decoded " << got.red() << " " << got.green() << " " << got.blue());
    CHECK(std::abs(got.red() - colours[i].red()) <= 3);
    CHECK(std::abs(got.green() - colours[i].green()) <= 3);
    CHECK(std::abs(got.blue() - colours[i].blue()) <= 3);
  }
}

TEST_CASE("a frame of the wrong format is refused") {
  const fs::path out = scratch().path() / "wrong-format.mp4";
  auto writer = Mp4Writer::open(out, {64, 64, 10.0, VideoCodec::H264, 20}, std::nullopt);
  REQUIRE(writer.ok());
  const QImage argb(64, 64, QImage::Format_ARGB32);
  auto written = writer.value()->write(argb);
  REQUIRE_FALSE(written.ok());
  CHECK_THAT(written.error().text(), Catch::Contains("wrong size or format"));
}
