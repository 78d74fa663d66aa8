#pragma once

#include "core/Error.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace twh {

/// One spoken word of a transcript, [startSeconds, endSeconds).
struct TranscriptWord {
  double startSeconds = 0.0;
  double endSeconds = 0.0;
  std::string text;
};

/// Parses the GENEA transcript format: one "start<TAB>end<TAB>word" line per word, times in
/// seconds; blank lines and CRLF endings are accepted, words are kept in file order.
/// Refuses, with "file:line: what was expected", lines without three tab-separated fields,
/// times that are not finite non-negative numbers, and an end before its start.
Result<std::vector<TranscriptWord>> parseTranscript(std::string_view text,
                                                    const std::string& fileName);

/// Reads and parses a transcript file; refuses files that cannot be read or exceed 64 MB.
Result<std::vector<TranscriptWord>> readTranscript(const std::filesystem::path& path);

} // namespace twh
