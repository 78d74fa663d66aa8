#pragma once

#include "core/Error.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace twh {

/// Annotation files larger than this are refused before reading: 256 MiB, about a hundred
/// times the largest real ELAN file we know of.
inline constexpr std::size_t kMaxAnnotationFileBytes = 256u << 20;

/// The bytes of a regular file. Refuses, naming the file: a missing or unreadable file, a
/// folder, a file larger than maxBytes (checked before anything is allocated).
Result<std::string> readTextFile(const std::filesystem::path& file,
                                 std::size_t maxBytes = kMaxAnnotationFileBytes);

/// Writes text atomically with AtomicFile: readers see the old file or the complete new one.
Result<Done> writeTextFileAtomically(const std::filesystem::path& file, const std::string& text);

/// Milliseconds as seconds with exactly three decimals: 1500 -> "1.500", 1 -> "0.001".
std::string fixedSeconds(std::int64_t ms);

/// Text in double quotes with every inner double quote doubled (CSV and Praat alike).
std::string doubleQuoted(const std::string& text);

} // namespace twh
