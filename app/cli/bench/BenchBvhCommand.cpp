#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/motion/BvhReader.h"
#include "core/motion/BvhWriter.h"
#include "core/motion/JointRoles.h"
#include "core/takes/DemoTakeGenerator.h"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace twh::cli {

namespace {

namespace fs = std::filesystem;

template <class Work> double bestSeconds(int repeats, Work&& work) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    if (!work()) return -1.0;
    best = std::min(
        best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

} // namespace

int runBenchBvh(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh bench bvh [FILE] [--repeats N]",
      "Parses a BVH file with our reader (all cores, then one thread) and with Assimp's\n"
      "BVH importer in the same run, and prints MB/s for each and the ratio, then the time\n"
      "the joint roles and the floor take against the parse. Without\n"
      "FILE it writes a generated 10-minute TWH-shaped take (54,000 frames x 498\n"
      "values, 6 decimals) to a temporary folder first.",
      {{"repeats", "N", "runs of our reader, best kept (default 3)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() > 1) return failUsage("bench bvh takes at most one FILE");
  std::string error;
  const int repeats = int(cmd.wholeNumber("repeats", 1, 100, error).value_or(3));
  if (!error.empty()) return failUsage(error);

  fs::path path;
  fs::path scratch;
  if (cmd.positional().empty()) {
    scratch = fs::temp_directory_path() / ("twh-bench-bvh-" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    path = scratch / "take1_hasFingers_deep101_scale_local.bvh";
    std::cout << "generating a 10-minute demo take ..." << std::flush;
    DemoTakeOptions options;
    options.seconds = 600.0;
    if (auto written = writeBvhFile(path, generateDemoMotion(options), {6}); !written) {
      fs::remove_all(scratch);
      return failUsage(written.error().text());
    }
    std::cout << " done\n";
  } else {
    path = cmd.positional()[0];
  }
  auto cleanup = [&] {
    if (!scratch.empty()) fs::remove_all(scratch);
  };
  std::error_code ec;
  const double megabytes = double(fs::file_size(path, ec)) / 1e6;
  if (ec) {
    cleanup();
    return failUsage(path.string() + ": " + ec.message());
  }

  std::size_t frames = 0;
  std::optional<Error> failure;
  auto ours = [&](unsigned threads) {
    return bestSeconds(repeats, [&] {
      auto file = readBvh(path, {threads});
      if (!file)
        failure = file.error();
      else
        frames = file->motion.frameCount;
      return file.ok();
    });
  };
  const double oursAll = ours(0);
  const double oursOne = failure ? -1 : ours(1);
  if (failure) {
    cleanup();
    return failUsage(failure->text());
  }
  // What each joint is and where the floor is: done once a take after parsing.
  auto parsed = readBvh(path, {0});
  if (!parsed) {
    cleanup();
    return failUsage(parsed.error().text());
  }
  double floor = 0.0;
  const double roles = bestSeconds(repeats, [&] {
    floor = groundHeight(parsed->motion, inferJointRoles(parsed->motion.skeleton));
    return true;
  });
  std::size_t assimpKeys = 0;
  const double assimp = bestSeconds(1, [&] {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), 0);
    if (scene && scene->mNumAnimations > 0 && scene->mAnimations[0]->mNumChannels > 0)
      assimpKeys = scene->mAnimations[0]->mChannels[0]->mNumRotationKeys;
    return scene != nullptr;
  });
  cleanup();
  if (assimp < 0) return failUsage(path.string() + ": Assimp could not import the file");

  std::printf("file: %s (%.1f MB, %zu frames; Assimp read %zu keys per joint)\n",
              path.filename().c_str(), megabytes, frames, assimpKeys);
  std::printf("ours, all cores: %8.3f s  %8.1f MB/s\n", oursAll, megabytes / oursAll);
  std::printf("ours, 1 thread:  %8.3f s  %8.1f MB/s\n", oursOne, megabytes / oursOne);
  std::printf("assimp:          %8.3f s  %8.1f MB/s\n", assimp, megabytes / assimp);
  std::printf("1-thread parse ratio vs assimp: %.1f\n", assimp / oursOne);
  std::printf("bvh parse ratio vs assimp: %.1f\n", assimp / oursAll);
  std::printf("joint roles + floor:  %8.4f s  (%.2f%% of the all-cores parse; floor %.3g)\n", roles,
              100.0 * roles / oursAll, floor);
  return 0;
}

} // namespace twh::cli
