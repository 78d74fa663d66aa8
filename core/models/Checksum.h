#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

// The data checksum of model and checkpoint files.

namespace twh {

inline constexpr std::uint64_t kFnv1aStart = 1469598103934665603ull;

/// FNV-1a 64 of `size` bytes, continuing from `hash` (kFnv1aStart for a fresh sum), so
/// that data written in pieces is summed piece by piece.
inline std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t hash = kFnv1aStart) {
  for (std::size_t i = 0; i < size; ++i)
    hash = (hash ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return hash;
}

/// A checksum as the 16 lower-case hex digits the file headers store.
inline std::string checksumHex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

} // namespace twh
