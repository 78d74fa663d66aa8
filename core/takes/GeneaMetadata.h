#pragma once

#include "core/Error.h"
#include "core/takes/TakeScanner.h"

#include <filesystem>
#include <string>
#include <unordered_map>

namespace twh {

/// Finger capture of both sides of one GENEA 2023 take.
struct GeneaFingerFlags {
  FingerCapture mainAgent = FingerCapture::Unknown;
  FingerCapture interlocutor = FingerCapture::Unknown;
};

/// A split's metadata.csv: finger flags keyed by the lower-case take prefix.
using GeneaMetadata = std::unordered_map<std::string, GeneaFingerFlags>;

/// Reads metadata.csv with or without a header, comma, semicolon or tab separated. A header
/// names the side of each fingers column ("main..." / "interloc...") and may name the
/// prefix column ("prefix", "name", "take"); without one the prefix is the first column and
/// the first and second fingers values are the main agent's and the interlocutor's. Files
/// over 4 MB are refused.
Result<GeneaMetadata> readGeneaMetadata(const std::filesystem::path& path);

} // namespace twh
