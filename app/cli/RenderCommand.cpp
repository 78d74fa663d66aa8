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
#include <QImage>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <span>
#include <variant>

namespace twh::cli {
namespace {

std::string describe(const render::Camera& camera) {
  char text[256];
  std::snprintf(text, sizeof text, "--target %.2f,%.2f,%.2f --orbit %.2f,%.2f,%.2f --fov %.1f",
                camera.target.x, camera.target.y, camera.target.z, camera.yaw, camera.pitch,
                camera.distance, camera.fovY);
  std::string out = text;
  if (camera.roll != 0.0f) {
    std::snprintf(text, sizeof text, " --roll %.2f", camera.roll);
    out += text;
  }
  return out;
}

/// What `twh render` was asked for, checked before any file is read.
struct RenderOptions {
  std::vector<std::string> bvhs;
  std::vector<std::string> models;
  std::string out;
  std::string roles;
  std::string character;
  int width = 1280, height = 720;
  render::DrawMode mode = render::DrawMode::Mesh;
  render::Layout layout = render::Layout::Single;
  render::CameraPreset camera = render::CameraPreset::Front;
  render::CameraOptions cameraOptions;
  std::optional<std::vector<float>> target, orbit;
  std::optional<double> fov, roll;
  int samples = 4;
  bool fxaa = false;
  bool floor = true;
};

CommandLine renderCommandLine() {
  return CommandLine(
      "twh render --bvh FILE [--bvh FILE2] [--frame N | --time S] [--camera NAME] [--size WxH] "
      "[--mode mesh|skeleton|both] [--layout single|side|grid] [--model FILE.bvh ...] --out "
      "FILE.png",
      "Renders one frame of a take to a PNG with the same OpenGL renderer as the studio "
      "(offscreen;\n"
      "starts its own Xvfb when DISPLAY is unset). Prints the camera of the first view as options\n"
      "that reproduce it.",
      {{"bvh", "FILE", "a take's BVH; give it twice for the two participants of a dyadic take",
        true},
       {"frame", "N", "frame index from 0 (default 0)"},
       {"time", "S", "time in seconds instead of --frame"},
       {"camera", "NAME",
        "front (default), side, top, hands (both hands, each in half the pane), left-hand, "
        "right-hand or follow"},
       {"stabilise", "", "hand cameras turn with the wrist, fingers up (only the fingers move)"},
       {"target", "X,Y,Z", "camera target, overriding the preset's (first view)"},
       {"orbit", "YAW,PITCH,DIST", "camera yaw and pitch in degrees and distance (first view)"},
       {"roll", "DEG", "camera roll about the line of sight (first view)"},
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
       {"roles", "FILE",
        "roles file for the first take's skeleton (see twh skeleton); default FILE.bvh.roles.json "
        "if there"},
       {"character", "FILE",
        "a skinned character model (glTF, FBX, COLLADA...) drawn instead of the generated body, "
        "bound to the skeleton's joints by name (first --bvh)"},
       {"samples", "N", "MSAA samples (default 4; 0 turns multisampling off)"},
       {"fxaa", "on|off", "FXAA anti-aliasing pass (default off)"},
       {"out", "FILE.png", "where to write the image"}});
}

/// The options, or the usage error to report.
std::variant<RenderOptions, std::string> parseRenderOptions(const CommandLine& cmd) {
  RenderOptions o;
  if (!cmd.positional().empty())
    return std::string("render takes no positional arguments (see twh render --help)");
  o.bvhs = cmd.values("bvh");
  if (o.bvhs.empty() || o.bvhs.size() > 2) return std::string("render needs one or two --bvh FILE");
  if (!cmd.has("out")) return std::string("render needs --out FILE.png");
  o.out = *cmd.value("out");
  if (cmd.has("frame") && cmd.has("time")) return std::string("give --frame or --time, not both");
  std::string error;
  if (auto size = cmd.value("size")) {
    const auto numbers = parseNumbers(*size, 2, 'x');
    if (!numbers || (*numbers)[0] < 16 || (*numbers)[1] < 16 || (*numbers)[0] > 8192 ||
        (*numbers)[1] > 8192 || (*numbers)[0] != std::floor((*numbers)[0]) ||
        (*numbers)[1] != std::floor((*numbers)[1]))
      return std::string("--size expects WxH with whole numbers from 16 to 8192, e.g. 1280x720");
    o.width = int((*numbers)[0]), o.height = int((*numbers)[1]);
  }
  const std::string mode = cmd.value("mode").value_or("mesh");
  if (mode == "mesh")
    o.mode = render::DrawMode::Mesh;
  else if (mode == "skeleton")
    o.mode = render::DrawMode::Skeleton;
  else if (mode == "both")
    o.mode = render::DrawMode::Both;
  else
    return std::string("--mode expects mesh, skeleton or both");
  const auto layout = render::parseLayout(cmd.value("layout").value_or("single"));
  if (!layout) return std::string("--layout expects single, side or grid");
  o.layout = *layout;
  const auto preset = render::parseCameraPreset(cmd.value("camera").value_or("front"));
  if (!preset)
    return std::string("--camera expects front, side, top, hands, left-hand, right-hand or follow");
  o.camera = *preset;
  o.cameraOptions.stabilised = cmd.has("stabilise");
  if (cmd.has("target") && !(o.target = parseNumbers(*cmd.value("target"), 3, ',')))
    return std::string("--target expects X,Y,Z");
  if (cmd.has("orbit") && !(o.orbit = parseNumbers(*cmd.value("orbit"), 3, ',')))
    return std::string("--orbit expects YAW,PITCH,DISTANCE");
  if (cmd.has("fov") && !(o.fov = cmd.number("fov", 5, 120, error))) return error;
  if (cmd.has("roll") && !(o.roll = cmd.number("roll", -360, 360, error))) return error;
  if (cmd.has("samples")) {
    const auto value = cmd.number("samples", 0, 16, error);
    if (!value) return error;
    o.samples = int(*value);
  }
  const std::string fxaa = cmd.value("fxaa").value_or("off");
  if (fxaa != "on" && fxaa != "off") return std::string("--fxaa expects on or off");
  o.fxaa = fxaa == "on";
  o.floor = !cmd.has("no-floor");
  o.models = cmd.values("model");
  o.roles = cmd.value("roles").value_or("");
  o.character = cmd.value("character").value_or("");
  return o;
}

/// The frame asked for (--frame or --time), within the first take; the usage error otherwise.
std::variant<std::size_t, std::string> chosenFrame(const CommandLine& cmd, const Motion& first) {
  std::string error;
  if (cmd.has("frame")) {
    const auto value = cmd.number("frame", 0, double(first.frameCount - 1), error);
    if (!value || *value != std::floor(*value))
      return error.empty() ? "--frame expects a whole number" : error;
    return std::size_t(*value);
  }
  if (cmd.has("time")) {
    const auto value = cmd.number("time", 0, first.durationSeconds(), error);
    if (!value) return error;
    return std::min(std::size_t(std::llround(*value * first.fps())), first.frameCount - 1);
  }
  return std::size_t(0);
}

/// The characters of the takes at `frame` (a dyad's second placed in front of the first),
/// with the models' hands as ghosts on the first. Reports a failure and returns nullopt.
std::optional<render::Scene> buildScene(const RenderOptions& o, const std::vector<BvhFile>& files,
                                        std::size_t frame, bool& placedApart) {
  render::Scene scene;
  scene.mode = o.mode;
  scene.floor = o.floor;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto roles =
        loadRolesOrReport(files[i].motion.skeleton, o.bvhs[i], i == 0 ? o.roles : "");
    if (!roles) return std::nullopt;
    const double floor = groundHeight(files[i].motion, *roles);
    const bool imported = i == 0 && !o.character.empty();
    auto mesh = imported
                    ? render::importCharacter(o.character, files[i].motion.skeleton, *roles, floor)
                    : render::CharacterMesh::build(files[i].motion.skeleton, *roles, floor);
    if (!mesh) {
      failUsage(imported ? mesh.error().text() : o.bvhs[i] + ": " + mesh.error().message);
      return std::nullopt;
    }
    const std::size_t f = std::min(frame, files[i].motion.frameCount - 1);
    scene.characters.push_back(
        {mesh.value(), worldPose(files[i].motion, f), render::kBodyColours[i], {}});
  }
  placedApart = false;
  if (files.size() == 2) {
    const render::DyadPlacement placement =
        render::placePair(*scene.characters[0].mesh, worldPose(files[0].motion, 0),
                          *scene.characters[1].mesh, worldPose(files[1].motion, 0));
    render::applyPlacement(placement.second, scene.characters[1].pose);
    placedApart = placement.moved;
  }
  const Motion& first = files.front().motion;
  for (std::size_t i = 0; i < o.models.size(); ++i) {
    auto file = loadBvhOrReport(o.models[i]);
    if (!file) return std::nullopt;
    if (file->motion.skeleton.names != first.skeleton.names) {
      failUsage(o.models[i] + ": its joints differ from " + o.bvhs.front() + "'s");
      return std::nullopt;
    }
    const std::size_t f = std::min(frame, file->motion.frameCount - 1);
    scene.characters.front().ghosts.push_back(
        {worldPose(file->motion, f), render::kGhostColours[i % render::kGhostColours.size()],
         std::filesystem::path(o.models[i]).stem().string()});
  }
  return scene;
}

/// The views of the layout's panes: the camera asked for (side: beside the hands; grid: front,
/// side, top, hands), the first view's camera overridden by the options that set one.
std::vector<render::FrameView> renderViews(const RenderOptions& o, const render::Scene& scene,
                                           const std::string& when) {
  std::vector<render::CameraPreset> presets{o.camera};
  if (o.layout == render::Layout::SideBySide)
    presets = {o.camera == render::CameraPreset::Hands ? render::CameraPreset::Front : o.camera,
               render::CameraPreset::Hands};
  if (o.layout == render::Layout::Grid)
    presets = {render::CameraPreset::Front, render::CameraPreset::Side, render::CameraPreset::Top,
               render::CameraPreset::Hands};
  const std::vector<render::Pane> panes = render::layoutPanes(o.layout, o.width, o.height);
  std::vector<render::FrameView> views;
  for (std::size_t i = 0; i < presets.size(); ++i) {
    std::vector<render::FrameView> pane =
        render::presetViews(presets[i], scene, panes[i], o.cameraOptions);
    for (render::FrameView& view : pane)
      if (!view.label.empty()) view.label += ", " + when;
    views.insert(views.end(), pane.begin(), pane.end());
  }
  render::Camera& camera = views.front().camera;
  if (o.target) camera.target = {(*o.target)[0], (*o.target)[1], (*o.target)[2]};
  if (o.orbit)
    camera.yaw = (*o.orbit)[0], camera.pitch = (*o.orbit)[1], camera.distance = (*o.orbit)[2];
  if (o.fov) camera.fovY = float(*o.fov);
  if (o.roll) camera.roll = float(*o.roll);
  return views;
}

Result<Done> writePng(const QImage& image, const std::string& out) {
  QByteArray png;
  QBuffer buffer(&png);
  buffer.open(QIODevice::WriteOnly);
  if (!image.save(&buffer, "PNG")) return Error{out, 0, "could not encode the PNG"};
  auto file = AtomicFile::create(out);
  if (!file) return file.error();
  file->write({png.constData(), std::size_t(png.size())});
  return file->commit();
}

} // namespace

int runRender(const std::vector<std::string>& args) {
  CommandLine cmd = renderCommandLine();
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  auto parsed = parseRenderOptions(cmd);
  if (auto* error = std::get_if<std::string>(&parsed)) return failUsage(*error);
  const RenderOptions& o = std::get<RenderOptions>(parsed);

  std::vector<BvhFile> files;
  for (const std::string& path : o.bvhs) {
    auto file = loadBvhOrReport(path);
    if (!file) return 2;
    files.push_back(std::move(*file));
  }
  const Motion& first = files.front().motion;
  const auto chosen = chosenFrame(cmd, first);
  if (auto* error = std::get_if<std::string>(&chosen)) return failUsage(*error);
  const std::size_t frame = std::get<std::size_t>(chosen);
  bool placedApart = false;
  const std::optional<render::Scene> scene = buildScene(o, files, frame, placedApart);
  if (!scene) return 2;

  auto session = startGuiSession();
  if (!session) return 2;
  auto renderer = render::OffscreenRenderer::create(o.samples, o.fxaa);
  if (!renderer) return failUsage(renderer.error().text());
  char when[64];
  std::snprintf(when, sizeof when, "frame %zu (%.2f s)", frame, first.frameTimeAt(frame));
  const std::vector<render::FrameView> views = renderViews(o, *scene, when);
  auto image = renderer.value()->render(std::span(&*scene, 1), views, o.width, o.height);
  if (!image) return failUsage(image.error().text());
  if (auto written = writePng(*image, o.out); !written) return failUsage(written.error().text());
  if (placedApart)
    std::cout << "dyadic take: both participants stand on one spot; the second is placed "
              << render::kDyadSpacingCm / 100.0 << " m in front of the first, facing them\n";
  std::cout << "camera " << views.front().label.substr(0, views.front().label.find(',')) << ": "
            << describe(views.front().camera) << "\n"
            << "wrote " << o.out << " (" << o.width << "x" << o.height << ", "
            << renderer.value()->description() << ")\n";
  return 0;
}

} // namespace twh::cli
