#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/GuiSession.h"
#include "app/export/ClipExporter.h"
#include "core/annotations/AnnotationJson.h"
#include "render/OffscreenRenderer.h"

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <future>
#include <iostream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <variant>

extern char** environ;

namespace twh::cli {
namespace {

std::atomic<bool> interrupted{false};

void onInterrupt(int) {
  interrupted = true;
}

/// Parses WxH into the settings; an error message otherwise.
std::optional<std::string> parseSize(const std::string& text, exporter::ExportSettings& settings) {
  const auto numbers = parseNumbers(text, 2, 'x');
  if (!numbers || (*numbers)[0] != std::floor((*numbers)[0]) ||
      (*numbers)[1] != std::floor((*numbers)[1]))
    return "--size expects WxH in whole pixels, e.g. 1280x720";
  settings.width = int((*numbers)[0]);
  settings.height = int((*numbers)[1]);
  return std::nullopt;
}

namespace fs = std::filesystem;

/// A folder of its own under the system's temporary folder, removed with everything in it.
struct ScratchFolder {
  fs::path path;
  ScratchFolder()
      : path(fs::temp_directory_path() / ("twh-export-models-" + std::to_string(::getpid()))) {
    fs::create_directories(path);
  }
  ~ScratchFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

/// Synthesises the take's fingers with a model file by running `twh-ml synth` (beside this
/// executable; its stdout goes to /dev/null, its stderr is ours) into `out`; an error
/// message naming the model when it fails.
std::optional<std::string> synthesize(const std::string& model, const std::string& bvh,
                                      const std::optional<std::string>& wav, const fs::path& out) {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path ml = (error ? fs::path(".") : self.parent_path()) / "twh-ml";
  std::vector<std::string> argv{"twh-ml", "synth", "--model", model,
                                "--bvh",  bvh,     "--out",   out.string()};
  if (wav) argv.insert(argv.end(), {"--wav", *wav});
  std::vector<char*> pointers;
  for (std::string& a : argv)
    pointers.push_back(a.data());
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t child = 0;
  const int spawned = posix_spawn(&child, ml.c_str(), &actions, nullptr, pointers.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    return model + ": cannot run " + ml.string() +
           " to synthesise with it: " + std::strerror(spawned);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    return model + ": twh-ml synth failed on " + bvh + " (its message is above)";
  return std::nullopt;
}

CommandLine exportCommandLine() {
  return CommandLine(
      "twh export --bvh FILE [--wav FILE] [--model FILE.bvh ...] "
      "[--layout single|overlay|grid|compare-hands] [--camera NAME] [--from S] [--to S] "
      "[--size WxH] [--fps N] [--codec h264|mpeg4] "
      "(--out FILE.mp4 | --png-dir DIR)",
      "Renders a take, or a stretch of it, to an MP4 (H.264 or MPEG-4 part 2 with the take's\n"
      "audio as AAC) or a PNG sequence, with the same OpenGL renderer as the studio (offscreen;\n"
      "starts its own Xvfb when DISPLAY is unset). Motion is sampled at each video frame's time,\n"
      "slerped between captured frames. The output appears only when the export succeeds\n"
      "(Ctrl-C or an error leaves nothing).",
      {{"bvh", "FILE", "the take's BVH"},
       {"wav", "FILE", "the take's speech, cut to the range and muxed as AAC (default: silent)"},
       {"model", "FILE",
        "a model file (.twhm: the take's fingers are synthesised with it by twh-ml synth, from "
        "--wav when given) or a BVH of the same skeleton whose fingers a model synthesised; up "
        "to 3, repeatable",
        true},
       {"layout", "LAYOUT",
        "single (default), overlay (models' hands as ghosts over the take), grid (the take and "
        "up to 3 models, 2x2; without models four cameras) or compare-hands (the same panes "
        "through the hand cameras)"},
       {"camera", "NAME",
        "front (default), side, top, hands (both hands, each in half the pane), left-hand, "
        "right-hand or follow"},
       {"stabilise", "", "hand cameras turn with the wrist, fingers up (only the fingers move)"},
       {"hands-inset", "", "both hands in the bottom right corner of each body view"},
       {"no-reference-ghost", "",
        "leave out the captured hands drawn faintly under each model's in its pane"},
       {"from", "S", "start in seconds of the take (default 0)"},
       {"to", "S", "end in seconds of the take (default: its end)"},
       {"size", "WxH", "frame size, even, from 640x360 to 1920x1080 (default 1280x720)"},
       {"fps", "N", "frame rate, up to the take's (default 30)"},
       {"codec", "NAME", "h264 (default; libx264, falls back to mpeg4 when missing) or mpeg4"},
       {"crf", "N", "H.264 quality, 0 (lossless) to 51 (default 20; mpeg4 maps it to a qscale)"},
       {"samples", "N", "MSAA samples (default 0: FXAA alone, the fastest)"},
       {"fxaa", "on|off", "FXAA anti-aliasing pass (default on)"},
       {"no-burn-in", "", "leave out the take name, time code and pane labels"},
       {"burn-in", "annotation",
        "also burn in each annotation tier's current label (from the take's sidecar "
        "<take>.annotations.json)"},
       {"no-floor", "", "leave out the floor and its shadow"},
       {"roles", "FILE",
        "roles file for the take's skeleton (see twh skeleton); default FILE.bvh.roles.json if "
        "there"},
       {"character", "FILE",
        "a skinned character model (glTF, FBX, COLLADA...) drawn instead of the generated body, "
        "bound to the take's joints by name"},
       {"png-dir", "DIR", "write a PNG sequence (and audio.wav) into this new folder instead"},
       {"out", "FILE.mp4", "the MP4 to write"}});
}

/// The settings the options give, or the usage error to report.
std::variant<exporter::ExportSettings, std::string> parseExportSettings(const CommandLine& cmd) {
  exporter::ExportSettings settings;
  const auto layout = exporter::parseExportLayout(cmd.value("layout").value_or("single"));
  if (!layout) return std::string("--layout expects single, overlay, grid or compare-hands");
  settings.layout = *layout;
  const auto camera = render::parseCameraPreset(cmd.value("camera").value_or("front"));
  if (!camera)
    return std::string("--camera expects front, side, top, hands, left-hand, right-hand or follow");
  settings.camera = *camera;
  settings.cameraOptions.stabilised = cmd.has("stabilise");
  settings.handsInset = cmd.has("hands-inset");
  settings.referenceGhost = !cmd.has("no-reference-ghost");
  const auto codec = exporter::parseVideoCodec(cmd.value("codec").value_or("h264"));
  if (!codec)
    return std::string("--codec expects h264 or mpeg4, not '" + *cmd.value("codec") + "'");
  settings.codec = *codec;
  if (auto size = cmd.value("size"))
    if (auto error = parseSize(*size, settings)) return *error;
  std::string error;
  if (cmd.has("from")) {
    const auto from = cmd.number("from", 0, 1e9, error);
    if (!from) return error;
    settings.from = *from;
  }
  if (cmd.has("to")) {
    const auto to = cmd.number("to", 0, 1e9, error);
    if (!to) return error;
    settings.to = *to;
  }
  if (cmd.has("fps")) {
    const auto fps = cmd.number("fps", 1e-3, 1000, error);
    if (!fps) return error;
    settings.fps = *fps;
  }
  if (cmd.has("crf")) {
    const auto crf = cmd.wholeNumber("crf", 0, 51, error);
    if (!crf) return error;
    settings.crf = int(*crf);
  }
  if (cmd.has("samples")) {
    const auto samples = cmd.wholeNumber("samples", 0, 16, error);
    if (!samples) return error;
    settings.samples = int(*samples);
  }
  const std::string fxaa = cmd.value("fxaa").value_or("on");
  if (fxaa != "on" && fxaa != "off") return std::string("--fxaa expects on or off");
  settings.fxaa = fxaa == "on";
  settings.burnIn = !cmd.has("no-burn-in");
  if (cmd.has("burn-in")) {
    if (*cmd.value("burn-in") != "annotation")
      return std::string("--burn-in expects annotation, not '" + *cmd.value("burn-in") + "'");
    if (!settings.burnIn) return std::string("give --burn-in annotation or --no-burn-in, not both");
    settings.burnInAnnotations = true;
  }
  settings.floor = !cmd.has("no-floor");
  settings.character = cmd.value("character").value_or("");
  settings.out = cmd.value("out").value_or("");
  settings.pngDir = cmd.value("png-dir").value_or("");
  return settings;
}

/// The take's annotations, for their burn-in.
Result<AnnotationDocument> annotationsForBurnIn(const std::string& bvh) {
  const fs::path sidecar = annotationSidecarPath(bvh);
  if (!fs::exists(sidecar))
    return Error{sidecar.string(), 0,
                 "no such file; --burn-in annotation reads the take's annotations there"};
  return readAnnotationsJson(sidecar);
}

} // namespace

int runExport(const std::vector<std::string>& args) {
  CommandLine cmd = exportCommandLine();
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (!cmd.positional().empty())
    return failUsage("export takes no positional arguments (see twh export --help)");
  if (!cmd.has("bvh")) return failUsage("export needs --bvh FILE");
  if (cmd.has("out") == cmd.has("png-dir"))
    return failUsage("export needs either --out FILE.mp4 or --png-dir DIR");
  auto parsed = parseExportSettings(cmd);
  if (auto* error = std::get_if<std::string>(&parsed)) return failUsage(*error);
  const exporter::ExportSettings settings = std::get<exporter::ExportSettings>(std::move(parsed));

  std::optional<AnnotationDocument> annotations;
  if (settings.burnInAnnotations) {
    auto read = annotationsForBurnIn(*cmd.value("bvh"));
    if (!read) return failUsage(read.error().text());
    annotations = std::move(read.value());
  }
  std::optional<ScratchFolder> scratch;
  std::vector<std::filesystem::path> models;
  for (const std::string& model : cmd.values("model")) {
    if (fs::path(model).extension() != ".twhm") {
      models.emplace_back(model);
      continue;
    }
    if (!scratch) scratch.emplace();
    // One folder per model: the BVH's stem is the model's label in the clip.
    const fs::path folder = scratch->path / std::to_string(models.size());
    fs::create_directories(folder);
    models.push_back(folder / (fs::path(model).stem().string() + ".bvh"));
    if (auto failed = synthesize(model, *cmd.value("bvh"), cmd.value("wav"), models.back()))
      return failUsage(*failed);
  }
  // Unreadable inputs are refused before a display is started (which may take seconds).
  std::vector<std::string> inputs{*cmd.value("bvh")};
  if (cmd.has("wav")) inputs.push_back(*cmd.value("wav"));
  for (const fs::path& model : models)
    inputs.push_back(model.string());
  for (const std::string& path : inputs)
    if (::access(path.c_str(), R_OK) != 0)
      return failUsage(Error{path, 0, std::string("cannot open: ") + std::strerror(errno)}.text());

  auto session = startGuiSession();
  if (!session) return 2;
  // The takes load on another thread while the renderer starts (~0.3 s for the four of a
  // grid, ~0.2 s). Started after the session: that sets the environment (DISPLAY) and the
  // locale, which a thread running meanwhile must not race with.
  auto loading = std::async(std::launch::async, [&] {
    return exporter::loadExportInput(*cmd.value("bvh"), cmd.value("wav").value_or(""), models,
                                     cmd.value("roles").value_or(""));
  });
  auto renderer = render::OffscreenRenderer::create(settings.samples, settings.fxaa);
  auto input = loading.get();
  if (!input) return failUsage(input.error().text());
  if (annotations) input->annotations = std::move(*annotations);
  if (auto range = exporter::validateExport(*input, settings); !range)
    return failUsage(range.error().text());
  if (!renderer) return failUsage(renderer.error().text());
  exporter::ExportControl control;
  control.cancel = &interrupted;
  const bool terminal = ::isatty(STDERR_FILENO);
  if (terminal)
    control.progress = [](std::size_t done, std::size_t total) {
      std::fprintf(stderr, "\rframe %zu / %zu", done, total);
    };
  std::signal(SIGINT, onInterrupt);
  std::signal(SIGTERM, onInterrupt);
  auto summary = exporter::exportClip(*input, settings, *renderer.value(), control);
  if (terminal) std::fprintf(stderr, "\n");
  if (!summary) return failUsage(summary.error().text());
  std::printf("wrote %s: %zu frames, %.3f s at %g fps, %dx%d, %s, in %.2f s (%.2fx real time)\n",
              summary->output.c_str(), summary->range.frames, summary->range.durationSeconds(),
              summary->range.fps, settings.width, settings.height, summary->encoding.c_str(),
              summary->wallSeconds, summary->range.durationSeconds() / summary->wallSeconds);
  return 0;
}

} // namespace twh::cli
