#pragma once

#include "core/Error.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace twh {

/// The naming scheme by which a take's files were recognised as belonging together.
enum class TakeScheme {
  Twh,       ///< take{N}_{hasFingers|noFingers}_{deep|shallow}{ID}_scale_local.bvh
  Genea2023, ///< {split}_2023_v0_{ID}_{main-agent|interloctr}.{bvh,wav,tsv}
  Genea2022, ///< {split}_2022_v0_{ID}.{bvh,wav,tsv}
  Stem,      ///< any other name: same stem in one folder or in bvh/ wav/ tsv/ siblings
};

/// Whether a participant's BVH holds captured finger motion, as its file name
/// (hasFingers / noFingers) or the GENEA metadata.csv (fingers_incl / fingers_excl) says.
/// Unknown when neither says; the BVH content is not looked at.
enum class FingerCapture { Unknown, Included, Excluded };

/// One person of a take: always a BVH, and the audio and transcript paired with it.
struct TakeParticipant {
  std::string role; ///< "deep5" / "shallow6" (TWH), "main-agent" / "interloctr", "speaker"
  std::filesystem::path bvh;
  std::optional<std::filesystem::path> wav; ///< absent: the take has no audio for them
  std::optional<std::filesystem::path> tsv; ///< absent: no transcript
  FingerCapture fingers = FingerCapture::Unknown;
};

/// The files of one recording: one participant per BVH, two for a dyadic TWH or GENEA
/// 2023 take (deep and shallow, main agent and interlocutor), one otherwise.
struct Take {
  std::string name; ///< "take14" ("session3/take14" inside a session folder),
                    ///< "trn_2023_v0_000", "trn_2022_v0_001", or the BVH's stem
  TakeScheme scheme = TakeScheme::Stem;
  std::vector<TakeParticipant> participants; ///< never empty; main agent first, then by role
};

/// What a folder scan found. Paths are the scanned folder joined with the path below it.
struct TakeScan {
  std::vector<Take> takes;                     ///< in natural order of name, then BVH path
  std::vector<std::filesystem::path> unpaired; ///< WAV and TSV files no BVH claimed
  std::vector<std::string> warnings;           ///< folders skipped, limits reached, bad metadata
};

/// Bounds that keep a scan of a hostile tree finite.
struct TakeScanLimits {
  int maxDepth = 16;               ///< folders deeper below the root are not entered
  std::size_t maxEntries = 200000; ///< directory entries visited before the scan stops
};

/// Finds the takes in `folder` and every sub-folder by file name alone (no file is opened
/// except metadata.csv). Does not follow symbolic links to folders (links to files are
/// taken), skips names starting with '.', and turns unreadable sub-folders, too deep trees
/// and the entry cap into warnings. Refuses a folder that does not exist, is not a folder
/// or cannot be listed.
Result<TakeScan> scanTakes(const std::filesystem::path& folder, const TakeScanLimits& limits = {});

/// The folder that holds all parts of a take whose file is in `dir`: `dir`, above any bvh/,
/// wav/, tsv/, main-agent/ and interloctr/ levels of the GENEA layout. A scan of it pairs
/// the file as a scan of the whole corpus does.
std::filesystem::path pairingFolder(std::filesystem::path dir);

/// What a BVH's file name says of its fingers (hasFingers / noFingers, any case, as a
/// scan reads it; metadata.csv is not looked at).
FingerCapture fingersFromFileName(const std::filesystem::path& bvh);

/// "TWH", "GENEA2023", "GENEA2022" or "Stem".
const char* schemeName(TakeScheme scheme);

/// Natural order for names: digit runs compare by value ("take2" before "take10"), other
/// characters case-insensitively; names equal that way fall back to byte order, so the
/// order is total.
bool naturalLess(std::string_view a, std::string_view b);

} // namespace twh
