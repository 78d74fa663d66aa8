#pragma once

#include "core/Error.h"

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// The training checkpoint, one versioned binary file of our own format, never code:
//   bytes 0-7   magic "TWHCHKPT"
//   bytes 8-11  format version, uint32 little-endian (kCheckpointFileVersion)
//   bytes 12-19 length of the header, uint64 little-endian
//   header      UTF-8 JSON: {"format": "twh-training-checkpoint", "version", "state": the
//               trainer's JSON object, "blobs": [{name, offset, bytes}], "data_bytes",
//               "data_fnv1a" (FNV-1a 64 of the data, hex)}
//   data        the blobs one after another (tensors as raw float32 little-endian)
// What the state and the blobs mean is TrainingCheckpoint.cpp's business.

namespace twh {

inline constexpr std::uint32_t kCheckpointFileVersion = 1;

/// One named run of bytes to store (a view: the caller keeps the bytes alive).
struct CheckpointBlob {
  std::string name;
  std::string_view bytes;
};

/// A checkpoint as read: the state object (JSON text) and the blobs by name.
class CheckpointContents {
public:
  std::string stateJson;
  /// The bytes of blob `name`, or nullopt when the file has no such blob.
  std::optional<std::string_view> blob(const std::string& name) const;

private:
  friend Result<CheckpointContents> readCheckpointFile(const std::filesystem::path& path);
  std::string data_;
  std::map<std::string, std::pair<std::size_t, std::size_t>, std::less<>> blobs_;
};

/// Writes the checkpoint atomically (readers see the old file or the whole new one).
/// `stateJson` must be a JSON object; blob names must be unique. Fails on I/O errors,
/// naming the file.
Result<Done> writeCheckpointFile(const std::filesystem::path& path, const std::string& stateJson,
                                 const std::vector<CheckpointBlob>& blobs);

/// Reads and checks a whole checkpoint: magic, version (older or newer refused with both
/// numbers), header JSON and field types, a blob table of unique names that fills the data
/// exactly, data size (truncation) and checksum. Never executes anything from the file.
Result<CheckpointContents> readCheckpointFile(const std::filesystem::path& path);

} // namespace twh
