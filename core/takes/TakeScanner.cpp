#include "core/takes/TakeScanner.h"

#include "core/takes/GeneaMetadata.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <map>
#include <unordered_map>

namespace twh {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxIdDigits = 9;
constexpr std::array kLayoutFolders = {"bvh", "wav", "tsv", "main-agent", "interloctr"};

enum class FileKind { Bvh, Wav, Tsv, Metadata };

struct FoundFile {
  fs::path path;
  FileKind kind;
  std::string sortKey; // path.generic_string(), computed once for sorting
};

// Case folding for names: ASCII only, whatever the locale.
char asciiLower(char c) {
  return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    c = asciiLower(c);
  return out;
}

bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

bool allDigits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), isDigit);
}

std::optional<FileKind> kindOf(const fs::path& path) {
  const std::string extension = lower(path.extension().string());
  if (extension == ".bvh") return FileKind::Bvh;
  if (extension == ".wav") return FileKind::Wav;
  if (extension == ".tsv") return FileKind::Tsv;
  if (lower(path.filename().string()) == "metadata.csv") return FileKind::Metadata;
  return std::nullopt;
}

// What a folder entry is, without following a link to a folder.
enum class EntryType { Folder, File, FolderLink, Other };

// The type cached by the listing is used where the platform gives one, so an ordinary
// file or folder costs no extra system call.
EntryType entryType(const fs::directory_entry& entry) {
  std::error_code ec;
  const bool link = entry.is_symlink(ec);
  if (ec) return EntryType::Other;
  const bool folder = entry.is_directory(ec);
  if (ec) return EntryType::Other;
  if (folder) return link ? EntryType::FolderLink : EntryType::Folder;
  const bool file = entry.is_regular_file(ec);
  return !ec && file ? EntryType::File : EntryType::Other;
}

bool isHidden(const fs::path& path) {
  const std::string name = path.filename().string();
  return !name.empty() && name.front() == '.';
}

// Lists the BVH, WAV, TSV and metadata.csv files below root without following folder
// links, within the depth and entry limits; trouble below the root becomes a warning.
Result<std::vector<FoundFile>> listFiles(const fs::path& root, const TakeScanLimits& limits,
                                         std::vector<std::string>& warnings) {
  std::error_code ec;
  const fs::file_status rootStatus = fs::status(root, ec);
  if (rootStatus.type() == fs::file_type::not_found)
    return Error{root.string(), 0, "no such folder"};
  if (ec) return Error{root.string(), 0, "cannot read folder: " + ec.message()};
  if (!fs::is_directory(rootStatus)) return Error{root.string(), 0, "not a folder"};

  std::vector<FoundFile> files;
  std::vector<std::pair<fs::path, int>> pending{{root, 0}};
  std::size_t entries = 0;
  std::size_t folderLinks = 0;
  bool tooDeep = false;
  while (!pending.empty()) {
    auto [dir, depth] = std::move(pending.back());
    pending.pop_back();
    fs::directory_iterator it(dir, ec);
    if (ec) {
      if (depth == 0) return Error{root.string(), 0, "cannot list folder: " + ec.message()};
      warnings.push_back(dir.string() + ": skipped, cannot list folder: " + ec.message());
      continue;
    }
    while (it != fs::directory_iterator()) {
      if (++entries > limits.maxEntries) {
        warnings.push_back(root.string() + ": scan stopped after " +
                           std::to_string(limits.maxEntries) +
                           " entries; files beyond them are missing");
        return files;
      }
      const fs::path& path = it->path();
      if (!isHidden(path)) {
        switch (entryType(*it)) {
        case EntryType::Folder:
          if (depth + 1 > limits.maxDepth)
            tooDeep = true;
          else
            pending.emplace_back(path, depth + 1);
          break;
        case EntryType::File:
          if (auto kind = kindOf(path)) files.push_back({path, *kind, path.generic_string()});
          break;
        case EntryType::FolderLink:
          ++folderLinks;
          break;
        case EntryType::Other:
          break;
        }
      }
      it.increment(ec);
      if (ec) {
        warnings.push_back(dir.string() + ": listing stopped early: " + ec.message());
        break;
      }
    }
  }
  if (tooDeep)
    warnings.push_back(root.string() + ": folders more than " + std::to_string(limits.maxDepth) +
                       " levels deep were not entered");
  if (folderLinks > 0)
    warnings.push_back(root.string() + ": " + std::to_string(folderLinks) +
                       " symbolic links to folders were not followed");
  return files;
}

// "take014" with prefix "take" -> 14; nullopt unless the rest is 1 to 9 digits.
std::optional<unsigned long> numberAfter(std::string_view token, std::string_view prefix) {
  if (!token.starts_with(prefix)) return std::nullopt;
  const std::string_view digits = token.substr(prefix.size());
  if (!allDigits(digits) || digits.size() > kMaxIdDigits) return std::nullopt;
  unsigned long value = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), value);
  return value;
}

// "deep5" / "Shallow06" -> "deep5" / "shallow6": a TWH participant token.
std::optional<std::string> twhRole(std::string_view token) {
  for (std::string_view side : {"deep", "shallow"})
    if (auto id = numberAfter(token, side)) return std::string(side) + std::to_string(*id);
  return std::nullopt;
}

bool isSplit(std::string_view token) {
  return token == "trn" || token == "val" || token == "tst";
}
bool isVersion(std::string_view token) {
  return token.size() > 1 && numberAfter(token, "v");
}

// What a file name says about the take it belongs to.
struct NameInfo {
  std::vector<std::string> tokens; // lower-case stem split at '_'
  std::vector<unsigned long> takeNumbers;
  std::vector<std::string> twhRoles;
  std::optional<TakeScheme> genea; // Genea2023 or Genea2022 when the name follows one
  std::string geneaTake;           // "trn_2023_v0_000"
  std::string geneaRole;           // "main-agent", "interloctr" or "speaker"
};

NameInfo readName(const fs::path& path) {
  NameInfo info;
  const std::string stem = lower(path.stem().string());
  for (std::size_t start = 0;;) {
    const std::size_t end = stem.find('_', start);
    info.tokens.push_back(stem.substr(start, end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  for (const std::string& token : info.tokens) {
    if (auto number = numberAfter(token, "take")) info.takeNumbers.push_back(*number);
    if (auto role = twhRole(token)) info.twhRoles.push_back(*role);
  }
  const auto& t = info.tokens;
  const bool geneaPrefix = t.size() >= 4 && isSplit(t[0]) && isVersion(t[2]) && allDigits(t[3]);
  if (geneaPrefix && t.size() == 5 && t[1] == "2023" &&
      (t[4] == "main-agent" || t[4] == "interloctr")) {
    info.genea = TakeScheme::Genea2023;
    info.geneaTake = t[0] + "_" + t[1] + "_" + t[2] + "_" + t[3];
    info.geneaRole = t[4];
  } else if (geneaPrefix && t.size() == 4 && t[1] == "2022") {
    info.genea = TakeScheme::Genea2022;
    info.geneaTake = stem;
    info.geneaRole = "speaker";
  }
  return info;
}

FingerCapture fingersFromName(const NameInfo& name) {
  for (const std::string& token : name.tokens) {
    if (token == "hasfingers") return FingerCapture::Included;
    if (token == "nofingers") return FingerCapture::Excluded;
  }
  return FingerCapture::Unknown;
}

// The number of the innermost "session{S}" folder in a generic path, as in the TWH release.
std::optional<unsigned long> sessionOf(std::string_view dir) {
  std::optional<unsigned long> session;
  for (std::size_t start = 0; start <= dir.size();) {
    const std::size_t end = std::min(dir.find('/', start), dir.size());
    if (auto number = numberAfter(lower(dir.substr(start, end - start)), "session"))
      session = number;
    start = end + 1;
  }
  return session;
}

// How many leading folders two generic paths share.
std::size_t sharedLeadingFolders(std::string_view a, std::string_view b) {
  std::size_t shared = 0;
  std::size_t i = 0;
  for (; i < a.size() && i < b.size() && a[i] == b[i]; ++i)
    if (a[i] == '/') ++shared;
  const bool folderEndsInA = i == a.size() || a[i] == '/';
  const bool folderEndsInB = i == b.size() || b[i] == '/';
  return shared + (folderEndsInA && folderEndsInB ? 1 : 0);
}

// A participant while pairing: where its take is and what may claim its audio.
struct Draft {
  std::size_t take = 0;
  TakeScheme scheme = TakeScheme::Stem;
  std::string dir; // the BVH's folder as a generic path
  fs::path anchor; // pairingFolder of that folder
  std::optional<unsigned long> session;
  TakeParticipant participant;
};

int roleRank(const std::string& role) {
  if (role == "main-agent") return 0;
  if (role == "interloctr") return 1;
  return 2;
}

bool pathLess(const fs::path& a, const fs::path& b) {
  return naturalLess(a.generic_string(), b.generic_string());
}

// Pairs the listed files into takes. `rootSession` is the session folder at or above the
// scanned folder, for files with none below it.
class TakePairing {
public:
  explicit TakePairing(std::optional<unsigned long> rootSession) : rootSession_(rootSession) {}

  void addBvh(const fs::path& path) {
    const NameInfo name = readName(path);
    const fs::path dir = path.parent_path();
    const fs::path anchor = pairingFolder(dir);
    const std::string dirKey = dir.generic_string();
    const std::optional<unsigned long> session = sessionOrRoot(dirKey);
    TakeParticipant participant;
    participant.role = "speaker";
    participant.bvh = path;
    participant.fingers = fingersFromName(name);
    TakeScheme scheme = TakeScheme::Stem;
    std::string takeName = path.stem().string();
    std::string schemeKey;
    if (name.genea) {
      scheme = *name.genea;
      takeName = name.geneaTake;
      participant.role = name.geneaRole;
      schemeKey = geneaKey(anchor, takeName, participant.role);
    } else if (name.takeNumbers.size() == 1 && name.twhRoles.size() == 1) {
      scheme = TakeScheme::Twh;
      takeName = "take" + std::to_string(name.takeNumbers.front());
      if (session) takeName = "session" + std::to_string(*session) + "/" + takeName;
      participant.role = name.twhRoles.front();
      schemeKey = twhKey(name.takeNumbers.front(), participant.role);
    }
    // Only the dyadic schemes gather several BVH files into one take.
    const bool dyadic = scheme == TakeScheme::Twh || scheme == TakeScheme::Genea2023;
    const std::string takeKey =
        std::string(schemeName(scheme)) + '\n' + anchor.generic_string() + '\n' + takeName;
    const auto existing = dyadic ? dyadicTakes_.find(takeKey) : dyadicTakes_.end();
    std::size_t take = takes_.size();
    if (existing != dyadicTakes_.end()) {
      take = existing->second;
    } else {
      takes_.push_back(Take{.name = takeName, .scheme = scheme, .participants = {}});
      if (dyadic) dyadicTakes_.emplace(takeKey, take);
    }
    const std::size_t index = drafts_.size();
    drafts_.push_back(Draft{take, scheme, dirKey, anchor, session, std::move(participant)});
    if (!schemeKey.empty()) bySchemeName_[schemeKey].push_back(index);
    byStem_[stemKey(anchor, path)].push_back(index);
  }

  void addMetadata(const fs::path& path) {
    metadataFiles_[pairingFolder(path.parent_path())] = path;
  }

  // Gives the WAV or TSV to the closest participant its name points at; else unpaired.
  void addCompanion(const fs::path& path, FileKind kind) {
    const NameInfo name = readName(path);
    const fs::path dir = path.parent_path();
    const fs::path anchor = pairingFolder(dir);
    const std::string dirKey = dir.generic_string();
    const std::optional<unsigned long> session = sessionOrRoot(dirKey);
    std::vector<std::size_t> candidates;
    const auto collect = [&](const std::string& key, auto& index) {
      if (auto it = index.find(key); it != index.end())
        candidates.insert(candidates.end(), it->second.begin(), it->second.end());
    };
    if (name.genea) {
      collect(geneaKey(anchor, name.geneaTake, name.geneaRole), bySchemeName_);
    } else {
      for (unsigned long take : name.takeNumbers)
        for (const std::string& role : name.twhRoles)
          collect(twhKey(take, role), bySchemeName_);
    }
    Draft* chosen = closestFree(candidates, dirKey, session, kind);
    if (!chosen) {
      candidates.clear();
      collect(stemKey(anchor, path), byStem_);
      chosen = closestFree(candidates, dirKey, session, kind);
    }
    if (!chosen) {
      unpaired_.push_back(path);
      return;
    }
    (kind == FileKind::Wav ? chosen->participant.wav : chosen->participant.tsv) = path;
  }

  TakeScan finish(std::vector<std::string> warnings) {
    applyMetadata(warnings);
    for (Draft& draft : drafts_)
      takes_[draft.take].participants.push_back(std::move(draft.participant));
    for (Take& take : takes_)
      std::sort(take.participants.begin(), take.participants.end(),
                [](const TakeParticipant& a, const TakeParticipant& b) {
                  if (roleRank(a.role) != roleRank(b.role))
                    return roleRank(a.role) < roleRank(b.role);
                  if (a.role != b.role) return naturalLess(a.role, b.role);
                  return pathLess(a.bvh, b.bvh);
                });
    std::sort(takes_.begin(), takes_.end(), [](const Take& a, const Take& b) {
      if (a.name != b.name) return naturalLess(a.name, b.name);
      return pathLess(a.participants.front().bvh, b.participants.front().bvh);
    });
    std::sort(unpaired_.begin(), unpaired_.end(), pathLess);
    return TakeScan{std::move(takes_), std::move(unpaired_), std::move(warnings)};
  }

private:
  std::optional<unsigned long> sessionOrRoot(std::string_view dir) const {
    const std::optional<unsigned long> session = sessionOf(dir);
    return session ? session : rootSession_;
  }

  static std::string twhKey(unsigned long take, const std::string& role) {
    return "twh\n" + std::to_string(take) + '\n' + role;
  }
  static std::string geneaKey(const fs::path& anchor, const std::string& take,
                              const std::string& role) {
    return "genea\n" + anchor.generic_string() + '\n' + take + '\n' + role;
  }
  static std::string stemKey(const fs::path& anchor, const fs::path& path) {
    return anchor.generic_string() + '\n' + lower(path.stem().string());
  }

  // The participant without this kind of file whose BVH folder shares the most leading
  // folders with `dir`, in a compatible session; the first in path order on a tie.
  Draft* closestFree(const std::vector<std::size_t>& candidates, std::string_view dir,
                     std::optional<unsigned long> session, FileKind kind) {
    Draft* best = nullptr;
    std::size_t bestShared = 0;
    for (std::size_t index : candidates) {
      Draft& draft = drafts_[index];
      const auto& slot = kind == FileKind::Wav ? draft.participant.wav : draft.participant.tsv;
      if (slot || (session && draft.session && *session != *draft.session)) continue;
      const std::size_t shared = sharedLeadingFolders(dir, draft.dir);
      if (!best || shared > bestShared) {
        best = &draft;
        bestShared = shared;
      }
    }
    return best;
  }

  void applyMetadata(std::vector<std::string>& warnings) {
    std::map<fs::path, GeneaMetadata> loaded;
    for (Draft& draft : drafts_) {
      if (draft.scheme != TakeScheme::Genea2023 && draft.scheme != TakeScheme::Genea2022) continue;
      const auto file = metadataFiles_.find(draft.anchor);
      if (file == metadataFiles_.end()) continue;
      auto table = loaded.find(draft.anchor);
      if (table == loaded.end()) {
        Result<GeneaMetadata> read = readGeneaMetadata(file->second);
        if (!read) warnings.push_back(read.error().text());
        table =
            loaded.emplace(draft.anchor, read ? std::move(read.value()) : GeneaMetadata{}).first;
      }
      const auto row = table->second.find(lower(takes_[draft.take].name));
      if (row == table->second.end()) continue;
      const FingerCapture value =
          draft.participant.role == "interloctr" ? row->second.interlocutor : row->second.mainAgent;
      if (value != FingerCapture::Unknown) draft.participant.fingers = value;
    }
  }

  std::optional<unsigned long> rootSession_;
  std::vector<Take> takes_;
  std::vector<Draft> drafts_;
  std::vector<fs::path> unpaired_;
  std::map<std::string, std::size_t> dyadicTakes_;
  std::unordered_map<std::string, std::vector<std::size_t>> bySchemeName_;
  std::unordered_map<std::string, std::vector<std::size_t>> byStem_;
  std::map<fs::path, fs::path> metadataFiles_;
};

} // namespace

FingerCapture fingersFromFileName(const fs::path& bvh) {
  return fingersFromName(readName(bvh));
}

fs::path pairingFolder(fs::path dir) {
  while (dir.has_filename() && std::find(kLayoutFolders.begin(), kLayoutFolders.end(),
                                         lower(dir.filename().string())) != kLayoutFolders.end())
    dir = dir.parent_path();
  return dir;
}

Result<TakeScan> scanTakes(const fs::path& folder, const TakeScanLimits& limits) {
  std::vector<std::string> warnings;
  Result<std::vector<FoundFile>> listed = listFiles(folder, limits, warnings);
  if (!listed) return listed.error();
  std::vector<FoundFile>& files = listed.value();
  std::sort(files.begin(), files.end(), [](const FoundFile& a, const FoundFile& b) {
    return naturalLess(a.sortKey, b.sortKey);
  });

  std::error_code ec;
  const fs::path absoluteRoot = fs::absolute(folder, ec);
  TakePairing pairing(sessionOf(ec ? folder.generic_string() : absoluteRoot.generic_string()));
  for (const FoundFile& file : files) {
    if (file.kind == FileKind::Bvh) pairing.addBvh(file.path);
    if (file.kind == FileKind::Metadata) pairing.addMetadata(file.path);
  }
  for (const FoundFile& file : files)
    if (file.kind == FileKind::Wav || file.kind == FileKind::Tsv)
      pairing.addCompanion(file.path, file.kind);
  return pairing.finish(std::move(warnings));
}

const char* schemeName(TakeScheme scheme) {
  switch (scheme) {
  case TakeScheme::Twh:
    return "TWH";
  case TakeScheme::Genea2023:
    return "GENEA2023";
  case TakeScheme::Genea2022:
    return "GENEA2022";
  case TakeScheme::Stem:
    return "Stem";
  }
  return "Stem";
}

bool naturalLess(std::string_view a, std::string_view b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (isDigit(a[i]) && isDigit(b[j])) {
      const std::size_t startA = i;
      const std::size_t startB = j;
      while (i < a.size() && isDigit(a[i]))
        ++i;
      while (j < b.size() && isDigit(b[j]))
        ++j;
      std::string_view runA = a.substr(startA, i - startA);
      std::string_view runB = b.substr(startB, j - startB);
      runA.remove_prefix(std::min(runA.find_first_not_of('0'), runA.size()));
      runB.remove_prefix(std::min(runB.find_first_not_of('0'), runB.size()));
      if (runA.size() != runB.size()) return runA.size() < runB.size();
      if (runA != runB) return runA < runB;
      continue;
    }
    const char ca = asciiLower(a[i]);
    const char cb = asciiLower(b[j]);
    if (ca != cb) return static_cast<unsigned char>(ca) < static_cast<unsigned char>(cb);
    ++i;
    ++j;
  }
  if (i < a.size() || j < b.size()) return j < b.size();
  return a < b;
}

} // namespace twh
