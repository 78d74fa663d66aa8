#include "core/synthesis/FeatureCache.h"
#include "core/takes/DemoTakeGenerator.h"

#include <catch2/catch.hpp>
#include <fstream>

using namespace twh;
namespace fs = std::filesystem;

namespace {

fs::path freshFolder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("twh-test-cache-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t fileCount(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

} // namespace

TEST_CASE("the feature cache stores, reuses and invalidates take frames") {
  const fs::path dir = freshFolder("takes");
  DemoTakeOptions options;
  options.seconds = 4;
  auto take = writeDemoTake(dir, options);
  REQUIRE(take.ok());
  const FeatureCache cache(dir / "cache");

  bool fromCache = true;
  auto first = cache.load(take->bvh, take->wav, &fromCache);
  REQUIRE(first.ok());
  CHECK_FALSE(fromCache);
  CHECK(first->frames == 40);
  CHECK(first->hasFingers);
  CHECK(fileCount(cache.folder()) == 1);
  // Voice features arrive in the inputs.
  float loudest = 0;
  for (std::size_t f = 0; f < first->frames; ++f)
    loudest = std::max(loudest, first->inputs[f * 184 + 182]);
  CHECK(first->inputDim == 184);
  CHECK(first->fingerJoints == 32);
  CHECK(first->layoutFingerprint == twhSynthesisSkeleton().layout.fingerprint());
  CHECK(loudest > 0.1f);

  auto second = cache.load(take->bvh, take->wav, &fromCache);
  REQUIRE(second.ok());
  CHECK(fromCache);
  CHECK(second->inputs == first->inputs);
  CHECK(second->fingerQuats == first->fingerQuats);

  // A changed take file gets a new entry, and the old one is removed; a temporary of another
  // process writing the entry at the same time (a rank of the same training job) stays.
  const auto before = *cache.entryPath(take->bvh, take->wav);
  fs::last_write_time(take->bvh, fs::last_write_time(take->bvh) + std::chrono::seconds(5));
  const auto after = *cache.entryPath(take->bvh, take->wav);
  CHECK(before != after);
  fs::path othersTemporary = after;
  othersTemporary += ".tmp-1-42";
  std::ofstream(othersTemporary) << "being written";
  auto third = cache.load(take->bvh, take->wav, &fromCache);
  REQUIRE(third.ok());
  CHECK_FALSE(fromCache);
  CHECK_FALSE(fs::exists(before));
  CHECK(fs::exists(othersTemporary));
  fs::remove(othersTemporary);
  CHECK(fileCount(cache.folder()) == 1);
  CHECK(fs::exists(after));

  // A damaged entry is recomputed, not trusted.
  fs::resize_file(after, fs::file_size(after) - 7);
  auto fourth = cache.load(take->bvh, take->wav, &fromCache);
  REQUIRE(fourth.ok());
  CHECK_FALSE(fromCache);
  CHECK(fourth->inputs == first->inputs);
  // Without the audio the take maps to another entry.
  CHECK(*cache.entryPath(take->bvh, std::nullopt) != after);
  fs::remove_all(dir);
}

TEST_CASE("cache file bodies are checked on decoding") {
  TakeFrames frames;
  frames.frames = 2;
  frames.inputDim = 184;
  frames.fingerJoints = 32;
  frames.layoutFingerprint = 7;
  frames.inputs.assign(2 * 184, 1.5f);
  frames.fingerQuats.assign(2 * 32 * 4, 0.5f);
  const std::string bytes = encodeTakeFrames(frames, 42);
  auto back = decodeTakeFrames(bytes, 42, "x.twhf");
  REQUIRE(back.ok());
  CHECK(back->inputs == frames.inputs);
  CHECK(back->layoutFingerprint == 7);
  CHECK(decodeTakeFrames(bytes, 43, "x.twhf").error().message ==
        "feature cache key does not match the take");
  CHECK(decodeTakeFrames(bytes.substr(0, bytes.size() - 4), 42, "x.twhf").error().message ==
        "feature cache file is truncated or oversized");
  std::string wrongVersion = bytes;
  wrongVersion[4] = char(kCacheFileVersion + 1);
  CHECK(decodeTakeFrames(wrongVersion, 42, "x.twhf").error().message ==
        "feature cache from another pipeline version");
  CHECK(decodeTakeFrames("TWHX", 42, "x.twhf").error().message == "not a feature cache file");
}
