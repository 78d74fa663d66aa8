#include "core/takes/Transcript.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace twh {

namespace {

constexpr std::uintmax_t kMaxTranscriptBytes = 64u << 20;

bool parseSeconds(std::string_view field, double& out) {
  while (!field.empty() && field.front() == ' ')
    field.remove_prefix(1);
  while (!field.empty() && field.back() == ' ')
    field.remove_suffix(1);
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, out);
  return result.ec == std::errc() && result.ptr == end && std::isfinite(out) && out >= 0.0;
}

} // namespace

Result<std::vector<TranscriptWord>> parseTranscript(std::string_view text,
                                                    const std::string& fileName) {
  std::vector<TranscriptWord> words;
  std::size_t lineNumber = 0;
  while (!text.empty()) {
    ++lineNumber;
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.find_first_not_of(" \t") == std::string_view::npos) continue;

    const std::size_t firstTab = line.find('\t');
    const std::size_t secondTab =
        firstTab == std::string_view::npos ? firstTab : line.find('\t', firstTab + 1);
    if (secondTab == std::string_view::npos)
      return Error{fileName, lineNumber, "expected start<TAB>end<TAB>word"};
    TranscriptWord word;
    if (!parseSeconds(line.substr(0, firstTab), word.startSeconds))
      return Error{fileName, lineNumber, "expected a start time in seconds"};
    if (!parseSeconds(line.substr(firstTab + 1, secondTab - firstTab - 1), word.endSeconds))
      return Error{fileName, lineNumber, "expected an end time in seconds"};
    if (word.endSeconds < word.startSeconds)
      return Error{fileName, lineNumber, "end time is before the start time"};
    word.text = std::string(line.substr(secondTab + 1));
    words.push_back(std::move(word));
  }
  return words;
}

Result<std::vector<TranscriptWord>> readTranscript(const std::filesystem::path& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return Error{path.string(), 0, "cannot read: " + error.message()};
  if (size > kMaxTranscriptBytes) return Error{path.string(), 0, "larger than 64 MB"};
  std::ifstream file(path, std::ios::binary);
  if (!file) return Error{path.string(), 0, "cannot open"};
  std::ostringstream text;
  text << file.rdbuf();
  return parseTranscript(text.str(), path.string());
}

} // namespace twh
