#include "core/takes/GeneaMetadata.h"

#include <algorithm>
#include <fstream>

namespace twh {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxMetadataBytes = 4u << 20;

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return out;
}

std::optional<FingerCapture> fingersValue(std::string_view cell) {
  if (cell == "fingers_incl" || cell == "finger_incl" || cell == "hasfingers")
    return FingerCapture::Included;
  if (cell == "fingers_excl" || cell == "finger_excl" || cell == "nofingers")
    return FingerCapture::Excluded;
  return std::nullopt;
}

bool isCellPadding(char c) {
  return c == ' ' || c == '"' || c == '\'' || c == '\r';
}

// Cells of one CSV line, trimmed of spaces and quotes, in lower case.
std::vector<std::string> splitCells(std::string_view line, char delimiter) {
  std::vector<std::string> cells;
  for (std::size_t start = 0;;) {
    const std::size_t end = line.find(delimiter, start);
    std::string_view cell = line.substr(start, end == std::string_view::npos ? end : end - start);
    while (!cell.empty() && isCellPadding(cell.front()))
      cell.remove_prefix(1);
    while (!cell.empty() && isCellPadding(cell.back()))
      cell.remove_suffix(1);
    cells.push_back(lower(cell));
    if (end == std::string_view::npos) return cells;
    start = end + 1;
  }
}

} // namespace

Result<GeneaMetadata> readGeneaMetadata(const fs::path& path) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return Error{path.string(), 0, "cannot read metadata: " + ec.message()};
  if (size > kMaxMetadataBytes)
    return Error{path.string(), 0,
                 "metadata is " + std::to_string(size) + " bytes; at most " +
                     std::to_string(kMaxMetadataBytes) + " are read"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string(), 0, "cannot open metadata"};

  enum class Side { Unnamed, MainAgent, Interlocutor };
  std::vector<Side> sides;
  std::optional<std::size_t> namedKeyColumn;
  char delimiter = 0;
  GeneaMetadata metadata;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (delimiter == 0) {
      delimiter = ',';
      for (char candidate : {';', '\t'})
        if (std::count(line.begin(), line.end(), candidate) >
            std::count(line.begin(), line.end(), delimiter))
          delimiter = candidate;
    }
    const std::vector<std::string> cells = splitCells(line, delimiter);
    const bool hasValue = std::any_of(cells.begin(), cells.end(),
                                      [](const std::string& c) { return fingersValue(c); });
    if (!hasValue) {
      if (metadata.empty() && sides.empty()) {
        for (std::size_t c = 0; c < cells.size(); ++c) {
          const std::string& header = cells[c];
          sides.push_back(header.find("interloc") != std::string::npos ? Side::Interlocutor
                          : header.find("main") != std::string::npos   ? Side::MainAgent
                                                                       : Side::Unnamed);
          if (!namedKeyColumn && (header.find("prefix") != std::string::npos ||
                                  header.find("name") != std::string::npos ||
                                  header.find("take") != std::string::npos))
            namedKeyColumn = c;
        }
      }
      continue;
    }
    const std::size_t keyColumn = namedKeyColumn.value_or(0);
    if (keyColumn >= cells.size() || cells[keyColumn].empty()) continue;
    GeneaFingerFlags row;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto value = fingersValue(cells[c]);
      if (!value) continue;
      const Side side = c < sides.size() ? sides[c] : Side::Unnamed;
      if (side == Side::MainAgent)
        row.mainAgent = *value;
      else if (side == Side::Interlocutor)
        row.interlocutor = *value;
      else if (row.mainAgent == FingerCapture::Unknown)
        row.mainAgent = *value;
      else if (row.interlocutor == FingerCapture::Unknown)
        row.interlocutor = *value;
    }
    metadata[cells[keyColumn]] = row;
  }
  if (in.bad()) return Error{path.string(), 0, "cannot read metadata"};
  return metadata;
}

} // namespace twh
