#include "core/annotations/EafFormat.h"
#include "core/annotations/TextFile.h"
#include "core/features/ExtractFeatures.h"
#include "core/features/FeatureCsv.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <map>
#include <pugixml.hpp>
#include <set>
#include <sstream>

namespace twh {

namespace {

constexpr const char* kNoteType = "twh-note";
constexpr const char* kPlainType = "default-lt";
constexpr const char* kLanguage = "und";

/// `base`, or `base 2`, `base 3`, ... whichever is not yet in `taken`; then taken.
std::string claimName(std::set<std::string>& taken, const std::string& base) {
  std::string name = base;
  for (int n = 2; taken.count(name); ++n)
    name = base + " " + std::to_string(n);
  taken.insert(name);
  return name;
}

/// "a12", "ts3", "cveid0": ELAN's id style (built by appending: GCC 12 warns falsely on
/// `"a" + std::to_string(n)`).
std::string idText(const char* prefix, std::size_t number) {
  std::string id = prefix;
  id += std::to_string(number);
  return id;
}

struct StringWriter : pugi::xml_writer {
  std::string text;
  void write(const void* data, std::size_t size) override {
    text.append(static_cast<const char*>(data), size);
  }
};

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

/// A path as URL path text: bytes outside [A-Za-z0-9-._~/] percent-encoded.
std::string encodedPath(const std::filesystem::path& path) {
  std::string encoded;
  for (unsigned char c : path.generic_string()) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~' || c == '/') {
      encoded += char(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      encoded += hex;
    }
  }
  return encoded;
}

} // namespace

std::string fileUrl(const std::filesystem::path& absolutePath) {
  return "file://" + encodedPath(absolutePath);
}

std::string annotationsToEaf(const AnnotationDocument& document, const EafLinks& links) {
  pugi::xml_document xml;
  auto declaration = xml.append_child(pugi::node_declaration);
  declaration.append_attribute("version") = "1.0";
  declaration.append_attribute("encoding") = "UTF-8";
  auto root = xml.append_child("ANNOTATION_DOCUMENT");
  root.append_attribute("AUTHOR") = "";
  root.append_attribute("DATE") = links.date.c_str();
  root.append_attribute("FORMAT") = "3.0";
  root.append_attribute("VERSION") = "3.0";
  root.append_attribute("xmlns:xsi") = "http://www.w3.org/2001/XMLSchema-instance";
  root.append_attribute("xsi:noNamespaceSchemaLocation") =
      "http://www.mpi.nl/tools/elan/EAFv3.0.xsd";

  auto header = root.append_child("HEADER");
  header.append_attribute("MEDIA_FILE") = "";
  header.append_attribute("TIME_UNITS") = "milliseconds";
  if (!links.mediaUrl.empty()) {
    auto media = header.append_child("MEDIA_DESCRIPTOR");
    media.append_attribute("MEDIA_URL") = links.mediaUrl.c_str();
    media.append_attribute("MIME_TYPE") = "audio/x-wav";
    media.append_attribute("RELATIVE_MEDIA_URL") = links.relativeMediaUrl.c_str();
  }
  if (!links.featuresUrl.empty()) {
    auto linked = header.append_child("LINKED_FILE_DESCRIPTOR");
    linked.append_attribute("LINK_URL") = links.featuresUrl.c_str();
    linked.append_attribute("MIME_TYPE") = "text/plain";
    linked.append_attribute("RELATIVE_LINK_URL") = links.relativeFeaturesUrl.c_str();
    if (!links.mediaUrl.empty())
      linked.append_attribute("ASSOCIATED_WITH") = links.mediaUrl.c_str();
  }
  auto lastId = header.append_child("PROPERTY");
  lastId.append_attribute("NAME") = "lastUsedAnnotationId";

  // Time slots in time order, two per interval: ts ids are assigned after sorting.
  std::vector<std::pair<std::int64_t, std::size_t>> boundaries; // (time, 2 * flat interval + end)
  for (const Tier& tier : document.tiers())
    for (const Interval& interval : tier.intervals) {
      boundaries.emplace_back(interval.startMs, boundaries.size());
      boundaries.emplace_back(interval.endMs, boundaries.size());
    }
  std::sort(boundaries.begin(), boundaries.end());
  std::vector<std::size_t> slotOf(boundaries.size());
  auto timeOrder = root.append_child("TIME_ORDER");
  for (std::size_t i = 0; i < boundaries.size(); ++i) {
    slotOf[boundaries[i].second] = i + 1;
    auto slot = timeOrder.append_child("TIME_SLOT");
    slot.append_attribute("TIME_SLOT_ID") = idText("ts", i + 1).c_str();
    slot.append_attribute("TIME_VALUE") = static_cast<long long>(boundaries[i].first);
  }

  // One controlled vocabulary per distinct (name, entries); tiers share equal ones.
  std::set<std::string> cvIds, typeIds{kPlainType, kNoteType}, tierIds;
  for (const Tier& tier : document.tiers())
    tierIds.insert(tier.name);
  std::vector<std::pair<Vocabulary, std::string>>
      vocabularies; // vocabulary, CV_ID (= its type's id)
  std::vector<std::string> tierType;
  for (const Tier& tier : document.tiers()) {
    if (!tier.vocabulary) {
      tierType.push_back(kPlainType);
      continue;
    }
    auto same = std::find_if(vocabularies.begin(), vocabularies.end(),
                             [&](const auto& known) { return known.first == *tier.vocabulary; });
    if (same == vocabularies.end()) {
      std::string id = claimName(cvIds, tier.vocabulary->name);
      typeIds.insert(id);
      vocabularies.emplace_back(*tier.vocabulary, id);
      same = vocabularies.end() - 1;
    }
    tierType.push_back(same->second);
  }

  std::size_t annotationId = 0, flat = 0;
  bool anyNotes = false;
  for (std::size_t t = 0; t < document.tiers().size(); ++t) {
    const Tier& tier = document.tiers()[t];
    auto element = root.append_child("TIER");
    element.append_attribute("LINGUISTIC_TYPE_REF") = tierType[t].c_str();
    if (!tier.participant.empty())
      element.append_attribute("PARTICIPANT") = tier.participant.c_str();
    element.append_attribute("TIER_ID") = tier.name.c_str();
    const std::size_t firstId = annotationId + 1;
    for (const Interval& interval : tier.intervals) {
      auto alignable = element.append_child("ANNOTATION").append_child("ALIGNABLE_ANNOTATION");
      alignable.append_attribute("ANNOTATION_ID") = idText("a", ++annotationId).c_str();
      if (tier.vocabulary && !interval.label.empty()) {
        const auto& entries = tier.vocabulary->entries;
        const auto entry =
            std::find(entries.begin(), entries.end(), interval.label) - entries.begin();
        alignable.append_attribute("CVE_REF") = idText("cveid", entry).c_str();
      }
      alignable.append_attribute("TIME_SLOT_REF1") = idText("ts", slotOf[2 * flat]).c_str();
      alignable.append_attribute("TIME_SLOT_REF2") = idText("ts", slotOf[2 * flat + 1]).c_str();
      alignable.append_child("ANNOTATION_VALUE").text() = interval.label.c_str();
      ++flat;
    }
    const bool hasNotes =
        std::any_of(tier.intervals.begin(), tier.intervals.end(),
                    [](const Interval& interval) { return !interval.note.empty(); });
    if (!hasNotes) continue;
    anyNotes = true;
    auto notes = root.append_child("TIER");
    notes.append_attribute("LINGUISTIC_TYPE_REF") = kNoteType;
    notes.append_attribute("PARENT_REF") = tier.name.c_str();
    if (!tier.participant.empty()) notes.append_attribute("PARTICIPANT") = tier.participant.c_str();
    notes.append_attribute("TIER_ID") = claimName(tierIds, tier.name + " notes").c_str();
    for (std::size_t i = 0; i < tier.intervals.size(); ++i) {
      if (tier.intervals[i].note.empty()) continue;
      auto ref = notes.append_child("ANNOTATION").append_child("REF_ANNOTATION");
      ref.append_attribute("ANNOTATION_ID") = idText("a", ++annotationId).c_str();
      ref.append_attribute("ANNOTATION_REF") = idText("a", firstId + i).c_str();
      ref.append_child("ANNOTATION_VALUE").text() = tier.intervals[i].note.c_str();
    }
  }
  lastId.text() = static_cast<unsigned long long>(annotationId);

  auto plain = root.append_child("LINGUISTIC_TYPE");
  plain.append_attribute("GRAPHIC_REFERENCES") = "false";
  plain.append_attribute("LINGUISTIC_TYPE_ID") = kPlainType;
  plain.append_attribute("TIME_ALIGNABLE") = "true";
  for (const auto& [vocabulary, id] : vocabularies) {
    auto type = root.append_child("LINGUISTIC_TYPE");
    type.append_attribute("CONTROLLED_VOCABULARY_REF") = id.c_str();
    type.append_attribute("GRAPHIC_REFERENCES") = "false";
    type.append_attribute("LINGUISTIC_TYPE_ID") = id.c_str();
    type.append_attribute("TIME_ALIGNABLE") = "true";
  }
  if (anyNotes) {
    auto type = root.append_child("LINGUISTIC_TYPE");
    type.append_attribute("CONSTRAINTS") = "Symbolic_Association";
    type.append_attribute("GRAPHIC_REFERENCES") = "false";
    type.append_attribute("LINGUISTIC_TYPE_ID") = kNoteType;
    type.append_attribute("TIME_ALIGNABLE") = "false";
  }
  auto language = root.append_child("LANGUAGE");
  language.append_attribute("LANG_DEF") = "http://cdb.iso.org/lg/CDB-00130975-001";
  language.append_attribute("LANG_ID") = kLanguage;
  language.append_attribute("LANG_LABEL") = "undetermined (und)";
  if (anyNotes) {
    auto constraint = root.append_child("CONSTRAINT");
    constraint.append_attribute("DESCRIPTION") = "1-1 association with a parent annotation";
    constraint.append_attribute("STEREOTYPE") = "Symbolic_Association";
  }
  for (const auto& [vocabulary, id] : vocabularies) {
    auto cv = root.append_child("CONTROLLED_VOCABULARY");
    cv.append_attribute("CV_ID") = id.c_str();
    for (std::size_t e = 0; e < vocabulary.entries.size(); ++e) {
      auto entry = cv.append_child("CV_ENTRY_ML");
      entry.append_attribute("CVE_ID") = idText("cveid", e).c_str();
      auto value = entry.append_child("CVE_VALUE");
      value.append_attribute("LANG_REF") = kLanguage;
      value.text() = vocabulary.entries[e].c_str();
    }
  }

  StringWriter out;
  xml.save(out, "    ", pugi::format_default, pugi::encoding_utf8);
  return out.text;
}

Result<EafExport> writeEaf(const std::filesystem::path& eaf, const AnnotationDocument& document,
                           const std::optional<std::filesystem::path>& wav) {
  EafLinks links;
  links.date = utcNow();
  EafExport written{eaf, std::nullopt};
  const auto folder = std::filesystem::absolute(eaf).parent_path();
  if (wav) {
    auto track = extractFeatures(*wav);
    if (!track) return track.error();
    auto csvPath = eaf;
    csvPath.replace_extension(".features.csv");
    std::ostringstream csv;
    csv << '#'; // ELAN reads every line not starting with '#' as data, the header too
    writeFeatureCsv(csv, *track);
    if (auto saved = writeTextFileAtomically(csvPath, csv.str()); !saved) return saved.error();
    written.featuresCsv = csvPath;
    const auto absoluteWav = std::filesystem::absolute(*wav).lexically_normal();
    links.mediaUrl = fileUrl(absoluteWav);
    const auto relativeWav = absoluteWav.lexically_relative(folder);
    links.relativeMediaUrl = encodedPath(relativeWav);
    if (!links.relativeMediaUrl.starts_with("."))
      links.relativeMediaUrl = "./" + links.relativeMediaUrl;
    links.featuresUrl = fileUrl(std::filesystem::absolute(csvPath).lexically_normal());
    links.relativeFeaturesUrl = "./" + encodedPath(csvPath.filename());
  }
  if (auto saved = writeTextFileAtomically(eaf, annotationsToEaf(document, links)); !saved)
    return saved.error();
  return written;
}

} // namespace twh
