#pragma once

#include "core/Error.h"
#include "core/synthesis/TakeFrames.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace twh {

/// Bumped whenever the pipeline's output for the same files changes (layout, resampling,
/// features), so that every cached file from an older pipeline is recomputed.
inline constexpr std::uint32_t kPipelineVersion = 1;
/// Bumped whenever the cache file's own layout changes (2: per-take layout sizes and
/// fingerprint).
inline constexpr std::uint32_t kCacheFileVersion = 2;

/// One binary file per take in a cache folder, so training over many takes streams from
/// disk. A file is named <hash of the paths>-<hash of paths, sizes, mtimes (the take's roles
/// file beside it included), kPipelineVersion and kCacheFileVersion>.twhf: when a take's
/// files change, or the pipeline does, the name
/// changes, the old file is deleted and the take is recomputed. Files are written
/// atomically; a damaged file is recomputed, never trusted.
class FeatureCache {
public:
  /// The folder is created on first write.
  explicit FeatureCache(std::filesystem::path folder) : folder_(std::move(folder)) {}

  /// The take's frames from the cache, or computed by loadTakeFrames and stored. `fromCache`
  /// (when given) tells which happened. Errors are those of reading the take or writing
  /// the cache file.
  Result<TakeFrames> load(const std::filesystem::path& bvh,
                          const std::optional<std::filesystem::path>& wav,
                          bool* fromCache = nullptr) const;

  /// The cache file a take maps to now; fails when a take file cannot be stat'ed.
  Result<std::filesystem::path> entryPath(const std::filesystem::path& bvh,
                                          const std::optional<std::filesystem::path>& wav) const;

  const std::filesystem::path& folder() const { return folder_; }

private:
  std::filesystem::path folder_;
};

/// Serialises frames as one cache file body (magic "TWHF", version, key, sizes, layout
/// fingerprint, floats) and parses it back; parsing refuses wrong magic, version, key or
/// size.
std::string encodeTakeFrames(const TakeFrames& frames, std::uint64_t key);
Result<TakeFrames> decodeTakeFrames(const std::string& bytes, std::uint64_t key,
                                    const std::string& file);

} // namespace twh
