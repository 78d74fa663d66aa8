#pragma once

#include "core/Error.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string_view>
#include <vector>

namespace twh {

/// Writes a file so that readers see either the old content or the complete new one:
/// data goes to a temporary file beside the target, which commit() flushes, syncs and
/// renames over it. Destroying an uncommitted AtomicFile removes the temporary file, so
/// a failed or cancelled write leaves nothing half-written. The temporary is named
/// `<target>.tmp-<pid>-<random>`; only a killed process leaves one behind.
class AtomicFile {
public:
  static Result<AtomicFile> create(const std::filesystem::path& path);

  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  ~AtomicFile();

  /// Appends bytes; a write error is remembered and reported by commit().
  void write(std::string_view bytes);
  /// The underlying stream, for libraries that want a FILE* (owned by this object).
  std::FILE* stream() { return file_; }
  const std::filesystem::path& temporaryPath() const { return temporary_; }

  Result<Done> commit();

private:
  AtomicFile(std::filesystem::path target, std::filesystem::path temporary, std::FILE* file);

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

/// How long nobody may have written a temporary before removeStaleTemporaries takes it.
inline constexpr std::chrono::minutes kStaleTemporaryAge{1};

/// Removes the temporaries killed processes left in `directory` (not in its subfolders):
/// regular files named `<name>.tmp-<pid>-<digits>` whose process no longer runs on this
/// machine and that were last written more than kStaleTemporaryAge ago (a writer on another
/// machine sharing the folder keeps its file fresh). Never follows symbolic links; skips
/// what it cannot read or remove. Returns the removed files.
std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& directory);

} // namespace twh
