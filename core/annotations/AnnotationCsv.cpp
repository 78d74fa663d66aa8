#include "core/annotations/AnnotationCsv.h"

#include "core/annotations/TextFile.h"

#include <cstdio>

namespace twh {

namespace {

std::string seconds(std::int64_t ms) {
  char text[32];
  std::snprintf(text, sizeof text, "%lld.%03lld", static_cast<long long>(ms / 1000),
                static_cast<long long>(ms % 1000));
  return text;
}

} // namespace

std::string csvField(const std::string& text) {
  const bool quote = text.find_first_of(",\"\r\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return text;
  std::string out = "\"";
  for (char c : text) {
    out += c;
    if (c == '"') out += '"';
  }
  return out + "\"";
}

std::string annotationsToCsv(const AnnotationDocument& document) {
  std::string out = std::string(kAnnotationCsvHeader) + "\n";
  for (const Tier& tier : document.tiers())
    for (const Interval& interval : tier.intervals)
      out += csvField(tier.name) + "," + seconds(interval.startMs) + "," + seconds(interval.endMs) +
             "," + csvField(interval.label) + "," + csvField(interval.note) + "\n";
  return out;
}

Result<Done> writeAnnotationsCsv(const std::filesystem::path& file,
                                 const AnnotationDocument& document) {
  return writeTextFileAtomically(file, annotationsToCsv(document));
}

} // namespace twh
