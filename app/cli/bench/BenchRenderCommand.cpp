#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/GuiSession.h"
#include "core/motion/ForwardKinematics.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/CameraPresets.h"
#include "render/OffscreenRenderer.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>

namespace twh::cli {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr int kWarmUpFrames = 5;

/// Poses the framing of still cameras is taken from, spread over the frames (as export).
constexpr std::size_t kFramingPoses = 24;

/// Still: each pane's preset framed once over all the frames, as export does and as a view
/// whose camera the user leaves alone (the hand cameras, which follow the hands, excepted).
/// Moving: framed on every frame's pose, so that the
/// camera moves every frame, as while orbiting or with the follow camera.
enum class Cameras { Still, Moving };

/// Renders `frames` consecutive frames of the take in the layout (poses, cameras, drawing
/// and reading the pixels back into a QImage, as export does) and returns frames per
/// second, or nullopt after printing the renderer's error.
std::optional<double> timeFrames(render::OffscreenRenderer& renderer, render::Layout layout,
                                 Cameras cameras, const Motion& motion, const Motion& ghost,
                                 std::shared_ptr<const render::CharacterMesh> mesh,
                                 std::size_t frames) {
  std::vector<render::CameraPreset> presets{render::CameraPreset::Front};
  if (layout == render::Layout::Grid)
    presets = {render::CameraPreset::Front, render::CameraPreset::Side, render::CameraPreset::Top,
               render::CameraPreset::Hands};
  const std::vector<render::Pane> panes = render::layoutPanes(layout, kWidth, kHeight);
  render::Scene scene;
  scene.characters.push_back({std::move(mesh), {}, render::kBodyColours[0], {}});
  scene.characters.front().ghosts.push_back({{}, render::kGhostColours[0], "seed 2"});
  // As export: the hand cameras follow the hands at every frame; the other presets of a
  // still grid are framed once over the frames drawn.
  std::vector<std::vector<render::FrameView>> paneViews(presets.size());
  auto frameViews = [&](const render::Scene& framing, bool followingOnly) {
    for (std::size_t p = 0; p < presets.size(); ++p)
      if (!followingOnly || render::followsPose(presets[p]))
        paneViews[p] = render::presetViews(presets[p], framing, panes[p]);
  };
  if (cameras == Cameras::Still) {
    render::Scene framing;
    const std::size_t total = frames + kWarmUpFrames;
    for (std::size_t i = 0; i < total; i += std::max<std::size_t>(1, total / kFramingPoses))
      framing.characters.push_back(
          {scene.characters.front().mesh, worldPose(motion, i % motion.frameCount), {}, {}});
    frameViews(framing, false);
  }
  std::uint64_t checksum = 0;
  auto collect = [&] {
    auto image = renderer.collect();
    if (!image) {
      std::cerr << "twh: " << image.error().text() << "\n";
      return false;
    }
    checksum += image->constBits()[std::size_t(image->sizeInBytes() / 2)];
    return true;
  };
  std::chrono::steady_clock::time_point start;
  std::clock_t cpuStart = 0;
  for (std::size_t i = 0; i < frames + kWarmUpFrames; ++i) {
    if (i == kWarmUpFrames) start = std::chrono::steady_clock::now(), cpuStart = std::clock();
    const std::size_t frame = i % motion.frameCount;
    scene.characters.front().pose = worldPose(motion, frame);
    scene.characters.front().ghosts.front().pose = worldPose(ghost, frame);
    frameViews(scene, cameras == Cameras::Still);
    std::vector<render::FrameView> views;
    for (const std::vector<render::FrameView>& pane : paneViews)
      views.insert(views.end(), pane.begin(), pane.end());
    // As export: frame i is submitted before frame i - 1 is read back.
    if (renderer.inFlight() == render::OffscreenRenderer::kInFlight && !collect())
      return std::nullopt;
    if (auto submitted = renderer.submit({&scene, 1}, views, kWidth, kHeight); !submitted) {
      std::cerr << "twh: " << submitted.error().text() << "\n";
      return std::nullopt;
    }
  }
  while (renderer.inFlight() > 0)
    if (!collect()) return std::nullopt;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  std::printf("%-6s %zu frames in %.2f s: %.1f fps (%.2f ms a frame; CPU %.2f ms a frame, all "
              "threads, Mesa's included; pixel checksum %llu)\n",
              cameras == Cameras::Moving       ? "moving"
              : layout == render::Layout::Grid ? "grid"
                                               : "single",
              frames, seconds, double(frames) / seconds, 1000.0 * seconds / double(frames),
              1000.0 * cpuSeconds / double(frames), static_cast<unsigned long long>(checksum));
  return double(frames) / seconds;
}

} // namespace

int runBenchRender(const std::vector<std::string>& args) {
  CommandLine cmd("twh bench render [--frames N] [--samples N] [--fxaa on|off]",
                  "Renders consecutive frames of a generated demo take at 1280x720 with ghost\n"
                  "hands of a second demo motion, as one front view and as the 2x2 grid (front,\n"
                  "side, top, hands), reading every frame's pixels back into an image as export\n"
                  "does, and prints frames per second of each. Cameras are still, framed over\n"
                  "all the frames as export frames a clip; the \"moving\" line is the front view\n"
                  "framed on every frame's pose, so that the camera moves every frame.",
                  {{"frames", "N", "frames per layout (default 300)"},
                   {"samples", "N", "MSAA samples (default 0, as twh export)"},
                   {"fxaa", "on|off", "FXAA pass (default on, as twh export)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (!cmd.positional().empty())
    return failUsage("bench render takes no positional arguments (see --help)");
  std::string error;
  const double frames = cmd.number("frames", 1, 100000, error).value_or(300.0);
  if (!error.empty()) return failUsage(error);
  const double samples = cmd.number("samples", 0, 16, error).value_or(0.0);
  if (!error.empty()) return failUsage(error);
  const std::string fxaa = cmd.value("fxaa").value_or("on");
  if (fxaa != "on" && fxaa != "off") return failUsage("--fxaa expects on or off");

  const double seconds = (frames + kWarmUpFrames) / 90.0 + 1.0;
  const Motion motion = generateDemoMotion({.seconds = seconds, .seed = 1});
  const Motion ghost = generateDemoMotion({.seconds = seconds, .seed = 2});
  const SkeletonRoles roles = inferJointRoles(motion.skeleton);
  auto mesh = render::CharacterMesh::build(motion.skeleton, roles, groundHeight(motion, roles));
  if (!mesh) return failUsage(mesh.error().message);

  auto session = startGuiSession();
  if (!session) return 2;
  auto renderer = render::OffscreenRenderer::create(int(samples), fxaa == "on");
  if (!renderer) return failUsage(renderer.error().text());
  std::printf("%dx%d, %.0f MSAA samples, FXAA %s, %s\n", kWidth, kHeight, samples, fxaa.c_str(),
              renderer.value()->description().c_str());
  auto time = [&](render::Layout layout, Cameras cameras) {
    return timeFrames(*renderer.value(), layout, cameras, motion, ghost, mesh.value(),
                      std::size_t(frames));
  };
  const auto grid = time(render::Layout::Grid, Cameras::Still);
  const auto moving = time(render::Layout::Single, Cameras::Moving);
  const auto single = time(render::Layout::Single, Cameras::Still);
  if (!grid || !moving || !single) return 2;
  std::printf("render fps 720p grid: %.1f\n", *grid);
  std::printf("render fps 720p single, camera moving every frame: %.1f\n", *moving);
  std::printf("render fps 720p single: %.1f\n", *single);
  return 0;
}

} // namespace twh::cli
