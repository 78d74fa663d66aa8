#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "app/cli/GuiSession.h"
#include "app/export/ClipExporter.h"
#include "core/takes/DemoTakeGenerator.h"
#include "render/OffscreenRenderer.h"

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace twh::cli {
namespace {

namespace fs = std::filesystem;

/// Exports the clip into `dir` and prints one line of figures; the ratio, or nullopt.
std::optional<double> timeExport(const exporter::ExportInput& input,
                                 exporter::ExportSettings settings, const fs::path& dir,
                                 render::OffscreenRenderer& renderer, const char* name) {
  settings.out = dir / (std::string(name) + ".mp4");
  const std::clock_t cpuStart = std::clock();
  auto summary = exporter::exportClip(input, settings, renderer);
  const double cpuSeconds = double(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  if (!summary) {
    std::cerr << "twh: " << summary.error().text() << "\n";
    return std::nullopt;
  }
  const double ratio = summary->range.durationSeconds() / summary->wallSeconds;
  const double frames = double(summary->range.frames);
  std::printf("%-6s %zu frames: %.2f s wall (render %.2f s on this thread, encode %.2f s on "
              "the worker), CPU %.1f ms a frame (all threads, Mesa's included), %.1f MB, %s\n",
              name, summary->range.frames, summary->wallSeconds, summary->renderSeconds,
              summary->encodeSeconds, 1000.0 * cpuSeconds / frames,
              double(fs::file_size(settings.out)) / 1e6, summary->encoding.c_str());
  return ratio;
}

} // namespace

int runBenchExport(const std::vector<std::string>& args) {
  CommandLine cmd("twh bench export [--seconds S] [--samples N] [--fxaa on|off] [--no-floor]",
                  "Exports a generated demo take as 1280x720 30 fps H.264 + AAC, once as the\n"
                  "grid (the take and three other demo motions) and once as a single view, and\n"
                  "prints how many times faster than real time each ran, render and encode\n"
                  "overlapping as in twh export.",
                  {{"seconds", "S", "length of the clip (default 10)"},
                   {"samples", "N", "MSAA samples (default 0, as twh export)"},
                   {"fxaa", "on|off", "FXAA pass (default on, as twh export)"},
                   {"no-floor", "", "leave out the floor and its shadow"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  std::string error;
  const double seconds = cmd.number("seconds", 1, 600, error).value_or(10.0);
  if (!error.empty()) return failUsage(error);
  const auto samples = cmd.wholeNumber("samples", 0, 16, error).value_or(0);
  if (!error.empty()) return failUsage(error);
  const std::string fxaa = cmd.value("fxaa").value_or("on");
  if (fxaa != "on" && fxaa != "off") return failUsage("--fxaa expects on or off");

  DemoTakeOptions options;
  options.seconds = seconds;
  DemoTake take = generateDemoTake(options);
  exporter::ExportInput input;
  input.takeName = "demo take1";
  input.take = std::move(take.motion);
  input.roles = inferJointRoles(input.take.skeleton);
  input.floor = groundHeight(input.take, input.roles);
  input.audio = std::move(take.voice);
  for (std::uint64_t seed = 2; seed <= 4; ++seed)
    input.models.push_back(
        {"seed " + std::to_string(seed), generateDemoMotion({.seconds = seconds, .seed = seed})});

  auto session = startGuiSession();
  if (!session) return 2;
  auto renderer = render::OffscreenRenderer::create(int(samples), fxaa == "on");
  if (!renderer) return failUsage(renderer.error().text());
  const fs::path dir =
      fs::temp_directory_path() / ("twh-bench-export-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  exporter::ExportSettings settings;
  settings.samples = int(samples);
  settings.fxaa = fxaa == "on";
  settings.floor = !cmd.has("no-floor");
  std::printf("%.0f s clip, 1280x720 at 30 fps, MSAA %d, FXAA %s, floor %s, %s\n", seconds,
              int(samples), fxaa.c_str(), settings.floor ? "on" : "off",
              renderer.value()->description().c_str());
  settings.layout = exporter::ExportLayout::Grid;
  const auto grid = timeExport(input, settings, dir, *renderer.value(), "grid");
  settings.layout = exporter::ExportLayout::Single;
  const auto single = timeExport(input, settings, dir, *renderer.value(), "single");
  fs::remove_all(dir);
  if (!grid || !single) return 2;
  std::printf("export x realtime 720p grid: %.2f\n", *grid);
  std::printf("export x realtime 720p single: %.2f\n", *single);
  return 0;
}

} // namespace twh::cli
