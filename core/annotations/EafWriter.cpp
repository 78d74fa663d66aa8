#include "core/annotations/EafFormat.h"
#include "core/annotations/TextFile.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <ctime>
#include <map>
#include <pugixml.hpp>
#include <set>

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

/// The XML declaration and the ANNOTATION_DOCUMENT root (EAF 3.0, dated `date`).
pugi::xml_node appendRoot(pugi::xml_document& xml, const std::string& date) {
  auto declaration = xml.append_child(pugi::node_declaration);
  declaration.append_attribute("version") = "1.0";
  declaration.append_attribute("encoding") = "UTF-8";
  auto root = xml.append_child("ANNOTATION_DOCUMENT");
  root.append_attribute("AUTHOR") = "";
  root.append_attribute("DATE") = date.c_str();
  root.append_attribute("FORMAT") = "3.0";
  root.append_attribute("VERSION") = "3.0";
  root.append_attribute("xmlns:xsi") = "http://www.w3.org/2001/XMLSchema-instance";
  root.append_attribute("xsi:noNamespaceSchemaLocation") =
      "http://www.mpi.nl/tools/elan/EAFv3.0.xsd";
  return root;
}

/// The HEADER with the media and the linked feature CSV, when there are. Returns its
/// lastUsedAnnotationId PROPERTY, whose value is known only once the tiers are written.
pugi::xml_node appendHeader(pugi::xml_node root, const EafLinks& links) {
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
  return lastId;
}

/// The TIME_ORDER: two slots per interval, numbered after sorting so that ids follow time.
/// Returns the slot number of every boundary, at 2 * (interval's index over all tiers) for
/// its start and one more for its end.
std::vector<std::size_t> appendTimeOrder(pugi::xml_node root, const AnnotationDocument& document) {
  std::vector<std::pair<std::int64_t, std::size_t>> boundaries; // (time, boundary)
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
  return slotOf;
}

/// The linguistic types of the tiers: one controlled vocabulary per distinct (name,
/// entries), shared by the tiers that have equal ones, each with a type of the same id.
struct TierTypes {
  std::vector<std::pair<Vocabulary, std::string>> vocabularies; ///< with CV_ID (= type id)
  std::vector<std::string> ofTier;                              ///< the type id of each tier
};

TierTypes tierTypes(const AnnotationDocument& document) {
  TierTypes types;
  // A vocabulary's id is also its type's id: never one of the fixed types'.
  std::set<std::string> cvIds{kPlainType, kNoteType};
  for (const Tier& tier : document.tiers()) {
    if (!tier.vocabulary) {
      types.ofTier.push_back(kPlainType);
      continue;
    }
    auto same = std::find_if(types.vocabularies.begin(), types.vocabularies.end(),
                             [&](const auto& known) { return known.first == *tier.vocabulary; });
    if (same == types.vocabularies.end()) {
      types.vocabularies.emplace_back(*tier.vocabulary, claimName(cvIds, tier.vocabulary->name));
      same = types.vocabularies.end() - 1;
    }
    types.ofTier.push_back(same->second);
  }
  return types;
}

/// Writes the TIERs, numbering annotations a1, a2, ... across them.
class TierWriter {
public:
  TierWriter(pugi::xml_node root, const std::vector<std::size_t>& slotOf)
      : root_(root), slotOf_(slotOf) {}

  /// A TIER of ALIGNABLE_ANNOTATIONs on the intervals' time slots; then, when the tier has
  /// notes, its "<name> notes" tier (a name no tier in `taken` has).
  void append(const Tier& tier, const std::string& type, std::set<std::string>& taken) {
    auto element = root_.append_child("TIER");
    element.append_attribute("LINGUISTIC_TYPE_REF") = type.c_str();
    if (!tier.participant.empty())
      element.append_attribute("PARTICIPANT") = tier.participant.c_str();
    element.append_attribute("TIER_ID") = tier.name.c_str();
    const std::size_t firstId = lastId_ + 1;
    for (const Interval& interval : tier.intervals) {
      auto alignable = element.append_child("ANNOTATION").append_child("ALIGNABLE_ANNOTATION");
      alignable.append_attribute("ANNOTATION_ID") = idText("a", ++lastId_).c_str();
      if (tier.vocabulary && !interval.label.empty()) {
        const auto& entries = tier.vocabulary->entries;
        const auto entry =
            std::find(entries.begin(), entries.end(), interval.label) - entries.begin();
        alignable.append_attribute("CVE_REF") = idText("cveid", entry).c_str();
      }
      alignable.append_attribute("TIME_SLOT_REF1") = idText("ts", slotOf_[2 * flat_]).c_str();
      alignable.append_attribute("TIME_SLOT_REF2") = idText("ts", slotOf_[2 * flat_ + 1]).c_str();
      alignable.append_child("ANNOTATION_VALUE").text() = interval.label.c_str();
      ++flat_;
    }
    const bool hasNotes =
        std::any_of(tier.intervals.begin(), tier.intervals.end(),
                    [](const Interval& interval) { return !interval.note.empty(); });
    if (hasNotes) appendNotes(tier, claimName(taken, tier.name + " notes"), firstId);
  }

  std::size_t lastId() const { return lastId_; }
  bool anyNotes() const { return anyNotes_; }

private:
  /// The notes as REF_ANNOTATIONs, each pointing to its interval's annotation (the tier's
  /// first is `firstId`), on a tier symbolically associated with the tier.
  void appendNotes(const Tier& tier, const std::string& name, std::size_t firstId) {
    anyNotes_ = true;
    auto notes = root_.append_child("TIER");
    notes.append_attribute("LINGUISTIC_TYPE_REF") = kNoteType;
    notes.append_attribute("PARENT_REF") = tier.name.c_str();
    if (!tier.participant.empty()) notes.append_attribute("PARTICIPANT") = tier.participant.c_str();
    notes.append_attribute("TIER_ID") = name.c_str();
    for (std::size_t i = 0; i < tier.intervals.size(); ++i) {
      if (tier.intervals[i].note.empty()) continue;
      auto ref = notes.append_child("ANNOTATION").append_child("REF_ANNOTATION");
      ref.append_attribute("ANNOTATION_ID") = idText("a", ++lastId_).c_str();
      ref.append_attribute("ANNOTATION_REF") = idText("a", firstId + i).c_str();
      ref.append_child("ANNOTATION_VALUE").text() = tier.intervals[i].note.c_str();
    }
  }

  pugi::xml_node root_;
  const std::vector<std::size_t>& slotOf_;
  std::size_t lastId_ = 0;
  std::size_t flat_ = 0; ///< index of the next interval over all tiers
  bool anyNotes_ = false;
};

/// The LINGUISTIC_TYPEs (plain, one per vocabulary, and the note type when there are
/// notes), the LANGUAGE of the vocabularies and the notes' CONSTRAINT, in the schema's order.
void appendTypes(pugi::xml_node root, const TierTypes& types, bool anyNotes) {
  auto plain = root.append_child("LINGUISTIC_TYPE");
  plain.append_attribute("GRAPHIC_REFERENCES") = "false";
  plain.append_attribute("LINGUISTIC_TYPE_ID") = kPlainType;
  plain.append_attribute("TIME_ALIGNABLE") = "true";
  for (const auto& [vocabulary, id] : types.vocabularies) {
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
}

/// A CONTROLLED_VOCABULARY per vocabulary, its entries cveid0, cveid1, ... in order.
void appendVocabularies(pugi::xml_node root, const TierTypes& types) {
  for (const auto& [vocabulary, id] : types.vocabularies) {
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
}

/// The links to the WAV and the feature CSV beside `eaf`: absolute URLs, and relative ones
/// from the EAF's folder, starting "./" or "../".
EafLinks mediaLinks(const std::filesystem::path& eaf, const std::filesystem::path& wav,
                    const std::filesystem::path& csv) {
  EafLinks links;
  const auto folder = std::filesystem::absolute(eaf).parent_path();
  const auto absoluteWav = std::filesystem::absolute(wav).lexically_normal();
  links.mediaUrl = fileUrl(absoluteWav);
  const auto relativeWav = absoluteWav.lexically_relative(folder);
  links.relativeMediaUrl = encodedPath(relativeWav);
  if (!links.relativeMediaUrl.starts_with("."))
    links.relativeMediaUrl = "./" + links.relativeMediaUrl;
  links.featuresUrl = fileUrl(std::filesystem::absolute(csv).lexically_normal());
  links.relativeFeaturesUrl = "./" + encodedPath(csv.filename());
  return links;
}

} // namespace

std::string fileUrl(const std::filesystem::path& absolutePath) {
  return "file://" + encodedPath(absolutePath);
}

std::string annotationsToEaf(const AnnotationDocument& document, const EafLinks& links) {
  pugi::xml_document xml;
  auto root = appendRoot(xml, links.date);
  auto lastId = appendHeader(root, links);
  const std::vector<std::size_t> slotOf = appendTimeOrder(root, document);
  const TierTypes types = tierTypes(document);
  std::set<std::string> tierNames; // note tiers get names no tier has
  for (const Tier& tier : document.tiers())
    tierNames.insert(tier.name);
  TierWriter tiers(root, slotOf);
  for (std::size_t t = 0; t < document.tiers().size(); ++t)
    tiers.append(document.tiers()[t], types.ofTier[t], tierNames);
  lastId.text() = static_cast<unsigned long long>(tiers.lastId());
  appendTypes(root, types, tiers.anyNotes());
  appendVocabularies(root, types);

  StringWriter out;
  xml.save(out, "    ", pugi::format_default, pugi::encoding_utf8);
  return out.text;
}

Result<EafExport> writeEaf(const std::filesystem::path& eaf, const AnnotationDocument& document,
                           const std::optional<EafMedia>& media) {
  EafLinks links;
  EafExport written{eaf, std::nullopt};
  if (media) {
    auto csvPath = eaf;
    csvPath.replace_extension(".features.csv");
    if (auto saved = writeTextFileAtomically(csvPath, media->featuresCsv); !saved)
      return saved.error();
    written.featuresCsv = csvPath;
    links = mediaLinks(eaf, media->wav, csvPath);
  }
  links.date = utcNow();
  if (auto saved = writeTextFileAtomically(eaf, annotationsToEaf(document, links)); !saved)
    return saved.error();
  return written;
}

} // namespace twh
