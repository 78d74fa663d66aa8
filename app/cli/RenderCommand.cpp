#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/GuiSession.h"
#include "core/io/AtomicFile.h"
#include "core/motion/ForwardKinematics.h"
#include "render/CameraPresets.h"
#include "render/DyadPlacement.h"
#include "render/ImportedCharacter.h"
#include "render/OffscreenRenderer.h"

#include <QBuffer>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace twh::cli {
namespace {

std::string describe(const render::Camera& camera) {
  char text[256];
  std::snprintf(text, sizeof text, "--target %.2f,%.2f,%.2f --orbit %.2f,%.2f,%.2f --fov %.1f",
                camera.target.x, camera.target.y, camera.target.z, camera.yaw, camera.pitch,
                camera.distance, camera.fovY);
  return text;
}

} // namespace

int runRender(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh render --bvh FILE [--bvh FILE2] [--frame N | --time S] [--camera NAME] [--size WxH] "
      "[--mode mesh|skeleton|both] [--layout single|side|grid] [--model FILE.bvh ...] --out "
      "FILE.png",
      "Renders one frame of a take to a PNG with the same OpenGL renderer as the studio "
      "(offscreen;\n"
      "starts its own Xvfb when DISPLAY is unset). Prints the camera of the first pane as options\n"
      "that reproduce it.",
      {{"bvh", "FILE", "a take's BVH; give it twice for the two participants of a dyadic take",
        true},
       {"frame", "N", "frame index from 0 (default 0)"},
       {"time", "S", "time in seconds instead of --frame"},
       {"camera", "NAME", "front (default), side, top, hands or follow"},
       {"target", "X,Y,Z", "camera target, overriding the preset's (first pane)"},
       {"orbit", "YAW,PITCH,DIST", "camera yaw and pitch in degrees and distance (first pane)"},
       {"fov", "DEG", "vertical field of view (default 30)"},
       {"size", "WxH", "image size in pixels (default 1280x720)"},
       {"mode", "MODE", "mesh (default), skeleton or both"},
       {"layout", "LAYOUT",
        "single (default), side (camera | hands) or grid (front, side, top, hands)"},
       {"model", "FILE.bvh",
        "fingers of another BVH of the same skeleton (a model's output), drawn "
        "as translucent ghost hands; repeatable",
        true},
       {"no-floor", "", "leave out the floor and its shadow"},
       {"roles", "FILE", "roles file for the first take's skeleton (see twh skeleton); default FILE.bvh.roles.json if there"},
       {"character", "FILE",
        "a skinned character model (glTF, FBX, COLLADA...) drawn instead of the generated body, "
        "bound to the skeleton's joints by name (first --bvh)"},
       {"samples", "N", "MSAA samples (default 4; 0 turns multisampling off)"},
       {"fxaa", "on|off", "FXAA anti-aliasing pass (default off)"},
       {"out", "FILE.png", "where to write the image"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (!cmd.positional().empty())
    return failUsage("render takes no positional arguments (see twh render --help)");
  const std::vector<std::string> bvhs = cmd.values("bvh");
  if (bvhs.empty() || bvhs.size() > 2) return failUsage("render needs one or two --bvh FILE");
  if (!cmd.has("out")) return failUsage("render needs --out FILE.png");
  if (cmd.has("frame") && cmd.has("time")) return failUsage("give --frame or --time, not both");

  int width = 1280, height = 720;
  if (auto size = cmd.value("size")) {
    const auto numbers = parseNumbers(*size, 2, 'x');
    if (!numbers || (*numbers)[0] < 16 || (*numbers)[1] < 16 || (*numbers)[0] > 8192 ||
        (*numbers)[1] > 8192 || (*numbers)[0] != std::floor((*numbers)[0]) ||
        (*numbers)[1] != std::floor((*numbers)[1]))
      return failUsage("--size expects WxH with whole numbers from 16 to 8192, e.g. 1280x720");
    width = int((*numbers)[0]), height = int((*numbers)[1]);
  }
  render::Scene scene;
  const std::string mode = cmd.value("mode").value_or("mesh");
  if (mode == "mesh")
    scene.mode = render::DrawMode::Mesh;
  else if (mode == "skeleton")
    scene.mode = render::DrawMode::Skeleton;
  else if (mode == "both")
    scene.mode = render::DrawMode::Both;
  else
    return failUsage("--mode expects mesh, skeleton or both");
  const auto layout = render::parseLayout(cmd.value("layout").value_or("single"));
  if (!layout) return failUsage("--layout expects single, side or grid");
  const auto preset = render::parseCameraPreset(cmd.value("camera").value_or("front"));
  if (!preset) return failUsage("--camera expects front, side, top, hands or follow");
  std::optional<std::vector<float>> target, orbit;
  if (cmd.has("target") && !(target = parseNumbers(*cmd.value("target"), 3, ',')))
    return failUsage("--target expects X,Y,Z");
  if (cmd.has("orbit") && !(orbit = parseNumbers(*cmd.value("orbit"), 3, ',')))
    return failUsage("--orbit expects YAW,PITCH,DISTANCE");
  std::string error;
  std::optional<double> fov;
  if (cmd.has("fov") && !(fov = cmd.number("fov", 5, 120, error))) return failUsage(error);
  double samples = 4;
  if (cmd.has("samples")) {
    const auto value = cmd.number("samples", 0, 16, error);
    if (!value) return failUsage(error);
    samples = *value;
  }
  const std::string fxaa = cmd.value("fxaa").value_or("off");
  if (fxaa != "on" && fxaa != "off") return failUsage("--fxaa expects on or off");
  scene.floor = !cmd.has("no-floor");

  std::vector<BvhFile> files;
  for (const std::string& path : bvhs) {
    auto file = loadBvhOrReport(path);
    if (!file) return 2;
    files.push_back(std::move(*file));
  }
  const Motion& first = files.front().motion;
  std::size_t frame = 0;
  if (cmd.has("frame")) {
    const auto value = cmd.number("frame", 0, double(first.frameCount - 1), error);
    if (!value || *value != std::floor(*value))
      return failUsage(error.empty() ? "--frame expects a whole number" : error);
    frame = std::size_t(*value);
  } else if (cmd.has("time")) {
    const auto value = cmd.number("time", 0, first.durationSeconds(), error);
    if (!value) return failUsage(error);
    frame = std::min(std::size_t(std::llround(*value * first.fps())), first.frameCount - 1);
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto roles =
        loadRolesOrReport(files[i].motion.skeleton, bvhs[i], i == 0 ? cmd.value("roles").value_or("") : "");
    if (!roles) return 2;
    const double floor = groundHeight(files[i].motion, *roles);
    auto mesh = i == 0 && cmd.has("character")
                    ? render::importCharacter(*cmd.value("character"), files[i].motion.skeleton, *roles, floor)
                    : render::CharacterMesh::build(files[i].motion.skeleton, *roles, floor);
    if (!mesh)
      return failUsage(i == 0 && cmd.has("character") ? mesh.error().text()
                                                      : bvhs[i] + ": " + mesh.error().message);
    const std::size_t f = std::min(frame, files[i].motion.frameCount - 1);
    scene.characters.push_back(
        {mesh.value(), worldPose(files[i].motion, f), render::kBodyColours[i], {}});
  }
  bool placedApart = false;
  if (files.size() == 2) {
    const render::DyadPlacement placement =
        render::placePair(*scene.characters[0].mesh, worldPose(files[0].motion, 0),
                          *scene.characters[1].mesh, worldPose(files[1].motion, 0));
    render::applyPlacement(placement.second, scene.characters[1].pose);
    placedApart = placement.moved;
  }
  const std::vector<std::string> models = cmd.values("model");
  for (std::size_t i = 0; i < models.size(); ++i) {
    auto file = loadBvhOrReport(models[i]);
    if (!file) return 2;
    if (file->motion.skeleton.names != first.skeleton.names)
      return failUsage(models[i] + ": its joints differ from " + bvhs.front() + "'s");
    const std::size_t f = std::min(frame, file->motion.frameCount - 1);
    scene.characters.front().ghosts.push_back(
        {worldPose(file->motion, f), render::kGhostColours[i % render::kGhostColours.size()],
         std::filesystem::path(models[i]).stem().string()});
  }

  auto session = startGuiSession();
  if (!session) return 2;
  auto renderer = render::OffscreenRenderer::create(int(samples), fxaa == "on");
  if (!renderer) return failUsage(renderer.error().text());

  std::vector<render::CameraPreset> presets{*preset};
  if (*layout == render::Layout::SideBySide)
    presets = {*preset == render::CameraPreset::Hands ? render::CameraPreset::Front : *preset,
               render::CameraPreset::Hands};
  if (*layout == render::Layout::Grid)
    presets = {render::CameraPreset::Front, render::CameraPreset::Side, render::CameraPreset::Top,
               render::CameraPreset::Hands};
  const std::vector<render::Pane> panes = render::layoutPanes(*layout, width, height);
  std::vector<render::SceneView> views;
  char when[64];
  std::snprintf(when, sizeof when, "frame %zu (%.2f s)", frame, first.frameTimeAt(frame));
  for (std::size_t i = 0; i < presets.size(); ++i) {
    render::Camera camera =
        render::presetCamera(presets[i], scene, float(panes[i].width) / float(panes[i].height));
    if (i == 0) {
      if (target) camera.target = {(*target)[0], (*target)[1], (*target)[2]};
      if (orbit)
        camera.yaw = (*orbit)[0], camera.pitch = (*orbit)[1], camera.distance = (*orbit)[2];
      if (fov) camera.fovY = float(*fov);
    }
    views.push_back({camera, std::string(render::cameraPresetName(presets[i])) + ", " + when});
  }
  auto image = renderer.value()->render(scene, *layout, views, width, height);
  if (!image) return failUsage(image.error().text());
  const std::string out = *cmd.value("out");
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image->save(&buffer, "PNG")) return failUsage(out + ": could not encode the PNG");
  auto file = AtomicFile::create(out);
  if (!file) return failUsage(file.error().text());
  file->write({png.constData(), std::size_t(png.size())});
  if (auto written = file->commit(); !written) return failUsage(written.error().text());
  if (placedApart)
    std::cout << "dyadic take: both participants stand on one spot; the second is placed "
              << render::kDyadSpacingCm / 100.0 << " m in front of the first, facing them\n";
  std::cout << "camera " << render::cameraPresetName(presets[0]) << ": "
            << describe(views[0].camera) << "\n"
            << "wrote " << out << " (" << width << "x" << height << ", "
            << renderer.value()->description() << ")\n";
  return 0;
}

} // namespace twh::cli
