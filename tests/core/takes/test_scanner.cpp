#include "core/takes/TakeScanner.h"
#include "tests/support/Skip.h"
#include "tests/support/TempDir.h"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace fs = std::filesystem;
using twh::FingerCapture;
using twh::Take;
using twh::TakeScan;
using twh::TakeScheme;

namespace {

// A folder tree of empty files under the system temp folder, removed afterwards.
class TempTree {
public:
  TempTree() = default;
  ~TempTree() {
    // Tests take permissions away; the root's owner gets them back so that it can be removed.
    std::error_code ec;
    fs::permissions(root(), fs::perms::owner_all, fs::perm_options::add, ec);
  }
  TempTree(const TempTree&) = delete;
  TempTree& operator=(const TempTree&) = delete;

  const fs::path& root() const { return dir_.path(); }
  fs::path operator/(const std::string& relative) const { return dir_ / relative; }

  fs::path touch(const std::string& relative, const std::string& content = "") const {
    const fs::path path = dir_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }

private:
  twh::test::TempDir dir_{"scan"};
};

TakeScan scan(const TempTree& tree, const twh::TakeScanLimits& limits = {}) {
  auto result = twh::scanTakes(tree.root(), limits);
  INFO((result ? std::string() : result.error().text()));
  REQUIRE(result.ok());
  return std::move(result).value();
}

std::vector<std::string> takeNames(const TakeScan& scan) {
  std::vector<std::string> names;
  for (const Take& take : scan.takes)
    names.push_back(take.name);
  return names;
}

std::vector<std::string> roles(const Take& take) {
  std::vector<std::string> out;
  for (const auto& participant : take.participants)
    out.push_back(participant.role);
  return out;
}

std::vector<std::string> relative(const TempTree& tree, const std::vector<fs::path>& paths) {
  std::vector<std::string> out;
  for (const fs::path& path : paths)
    out.push_back(path.lexically_relative(tree.root()).generic_string());
  return out;
}

const Take& takeNamed(const TakeScan& scan, const std::string& name) {
  const auto it = std::find_if(scan.takes.begin(), scan.takes.end(),
                               [&](const Take& take) { return take.name == name; });
  INFO("take " << name);
  REQUIRE(it != scan.takes.end());
  return *it;
}

} // namespace

TEST_CASE("TWH takes pair both participants and their audio by take number and token") {
  TempTree tree;
  const auto deep1 = tree.touch("take2_hasFingers_deep1_scale_local.bvh");
  const auto shallow2 = tree.touch("take2_noFingers_shallow2_scale_local.bvh");
  const auto deep1Wav = tree.touch("take2_deep1.wav");
  const auto shallow2Wav = tree.touch("take2_shallow2_audio.wav");
  const auto deep3 = tree.touch("take10_noFingers_deep3_scale_local.bvh");
  const auto shallow4 = tree.touch("take10_hasFingers_shallow4_scale_local.bvh");
  const auto deep3Wav = tree.touch("Take10_DEEP3_mic.WAV");
  tree.touch("take10_shallow9.wav");
  tree.touch("take2_deep7.wav");
  tree.touch("notes.txt");

  const TakeScan result = scan(tree);
  REQUIRE(takeNames(result) == std::vector<std::string>{"take2", "take10"});

  const Take& take2 = result.takes[0];
  CHECK(take2.scheme == TakeScheme::Twh);
  REQUIRE(roles(take2) == std::vector<std::string>{"deep1", "shallow2"});
  CHECK(take2.participants[0].bvh == deep1);
  CHECK(take2.participants[0].wav == deep1Wav);
  CHECK(take2.participants[0].fingers == FingerCapture::Included);
  CHECK(take2.participants[1].bvh == shallow2);
  CHECK(take2.participants[1].wav == shallow2Wav);
  CHECK(take2.participants[1].fingers == FingerCapture::Excluded);
  CHECK_FALSE(take2.participants[0].tsv);

  const Take& take10 = result.takes[1];
  REQUIRE(roles(take10) == std::vector<std::string>{"deep3", "shallow4"});
  CHECK(take10.participants[0].bvh == deep3);
  CHECK(take10.participants[0].wav == deep3Wav);
  CHECK(take10.participants[0].fingers == FingerCapture::Excluded);
  CHECK(take10.participants[1].bvh == shallow4);
  CHECK_FALSE(take10.participants[1].wav);
  CHECK(take10.participants[1].fingers == FingerCapture::Included);

  CHECK(relative(tree, result.unpaired) ==
        std::vector<std::string>{"take2_deep7.wav", "take10_shallow9.wav"});
  CHECK(result.warnings.empty());
}

TEST_CASE("TWH audio in a separate tree pairs within the same session") {
  TempTree tree;
  const auto bvh1 = tree.touch("mocap_data/session1/take3/take3_noFingers_deep5_scale_local.bvh");
  const auto bvh2 = tree.touch("mocap_data/session2/take3/take3_hasFingers_deep5_scale_local.bvh");
  const auto wav2 = tree.touch("audio_data/session2/take3/take3_deep5.wav");
  tree.touch("audio_data/session5/take3/take3_deep5.wav");

  const TakeScan result = scan(tree);
  REQUIRE(takeNames(result) == std::vector<std::string>{"session1/take3", "session2/take3"});
  CHECK(result.takes[0].participants.at(0).bvh == bvh1);
  CHECK_FALSE(result.takes[0].participants.at(0).wav);
  CHECK(result.takes[1].participants.at(0).bvh == bvh2);
  CHECK(result.takes[1].participants.at(0).wav == wav2);
  CHECK(relative(tree, result.unpaired) ==
        std::vector<std::string>{"audio_data/session5/take3/take3_deep5.wav"});
}

TEST_CASE("TWH audio goes to the participant in the nearest folder when numbers repeat") {
  TempTree tree;
  const auto bvhA = tree.touch("a/take5_noFingers_deep1_scale_local.bvh");
  const auto bvhB = tree.touch("b/take5_noFingers_deep1_scale_local.bvh");
  const auto wavB = tree.touch("b/audio/take5_deep1.wav");

  const TakeScan result = scan(tree);
  REQUIRE(result.takes.size() == 2);
  CHECK(result.takes[0].participants.at(0).bvh == bvhA);
  CHECK_FALSE(result.takes[0].participants.at(0).wav);
  CHECK(result.takes[1].participants.at(0).bvh == bvhB);
  CHECK(result.takes[1].participants.at(0).wav == wavB);
}

TEST_CASE("GENEA 2023 takes pair main agent and interlocutor with metadata fingers") {
  TempTree tree;
  for (const std::string id : {"000", "001"})
    for (const std::string role : {"main-agent", "interloctr"})
      for (const std::string kind : {"bvh", "wav", "tsv"})
        tree.touch("trn/" + role + "/" + kind + "/trn_2023_v0_" + id + "_" + role + "." + kind);
  tree.touch("trn/metadata.csv",
             "prefix,main-agent_id,main-agent_has_fingers,interloctr_id,interloctr_has_fingers\r\n"
             "trn_2023_v0_000,12,fingers_incl,7,fingers_excl\r\n"
             "trn_2023_v0_001,7,fingers_excl,12,fingers_incl\r\n");
  tree.touch("val/main-agent/bvh/val_2023_v0_004_main-agent.bvh");
  tree.touch("val/interloctr/bvh/val_2023_v0_004_interloctr.bvh");
  tree.touch("val/metadata.csv", "val_2023_v0_004, fingers_excl, fingers_incl\n");
  tree.touch("tst/main-agent/wav/tst_2023_v0_002_main-agent.wav");
  tree.touch("tst/main-agent/tsv/tst_2023_v0_002_main-agent.tsv");
  tree.touch("tst/interloctr/bvh/tst_2023_v0_002_interloctr.bvh");
  tree.touch("tst/interloctr/wav/tst_2023_v0_002_interloctr.wav");

  const TakeScan result = scan(tree);
  REQUIRE(takeNames(result) == std::vector<std::string>{"trn_2023_v0_000", "trn_2023_v0_001",
                                                        "tst_2023_v0_002", "val_2023_v0_004"});
  for (const Take& take : result.takes)
    CHECK(take.scheme == TakeScheme::Genea2023);

  const Take& first = result.takes[0];
  REQUIRE(roles(first) == std::vector<std::string>{"main-agent", "interloctr"});
  const auto& main = first.participants[0];
  CHECK(main.bvh == tree / "trn/main-agent/bvh/trn_2023_v0_000_main-agent.bvh");
  CHECK(main.wav == tree / "trn/main-agent/wav/trn_2023_v0_000_main-agent.wav");
  CHECK(main.tsv == tree / "trn/main-agent/tsv/trn_2023_v0_000_main-agent.tsv");
  CHECK(main.fingers == FingerCapture::Included);
  const auto& interlocutor = first.participants[1];
  CHECK(interlocutor.bvh == tree / "trn/interloctr/bvh/trn_2023_v0_000_interloctr.bvh");
  CHECK(interlocutor.wav == tree / "trn/interloctr/wav/trn_2023_v0_000_interloctr.wav");
  CHECK(interlocutor.tsv == tree / "trn/interloctr/tsv/trn_2023_v0_000_interloctr.tsv");
  CHECK(interlocutor.fingers == FingerCapture::Excluded);
  CHECK(result.takes[1].participants.at(0).fingers == FingerCapture::Excluded);
  CHECK(result.takes[1].participants.at(1).fingers == FingerCapture::Included);

  const Take& test = result.takes[2];
  REQUIRE(roles(test) == std::vector<std::string>{"interloctr"});
  CHECK(test.participants[0].wav == tree / "tst/interloctr/wav/tst_2023_v0_002_interloctr.wav");
  CHECK(test.participants[0].fingers == FingerCapture::Unknown);

  const Take& validation = result.takes[3];
  REQUIRE(roles(validation) == std::vector<std::string>{"main-agent", "interloctr"});
  CHECK(validation.participants[0].fingers == FingerCapture::Excluded);
  CHECK(validation.participants[1].fingers == FingerCapture::Included);
  CHECK_FALSE(validation.participants[0].wav);

  CHECK(relative(tree, result.unpaired) ==
        std::vector<std::string>{"tst/main-agent/tsv/tst_2023_v0_002_main-agent.tsv",
                                 "tst/main-agent/wav/tst_2023_v0_002_main-agent.wav"});
}

TEST_CASE("GENEA 2023 metadata with a header names the sides by column") {
  TempTree tree;
  tree.touch("trn/main-agent/bvh/trn_2023_v0_010_main-agent.bvh");
  tree.touch("trn/interloctr/bvh/trn_2023_v0_010_interloctr.bvh");
  tree.touch("trn/metadata.csv", "interloctr_fingers;main-agent_fingers;prefix\n"
                                 "\"fingers_incl\";\"fingers_excl\";\"trn_2023_v0_010\"\n");
  const TakeScan result = scan(tree);
  REQUIRE(result.takes.size() == 1);
  CHECK(result.takes[0].participants.at(0).role == "main-agent");
  CHECK(result.takes[0].participants.at(0).fingers == FingerCapture::Excluded);
  CHECK(result.takes[0].participants.at(1).fingers == FingerCapture::Included);
}

TEST_CASE("GENEA 2022 takes have one speaker from sibling bvh, wav and tsv folders") {
  TempTree tree;
  tree.touch("trn/bvh/trn_2022_v0_000.bvh");
  tree.touch("trn/wav/trn_2022_v0_000.wav");
  tree.touch("trn/tsv/trn_2022_v0_000.tsv");
  tree.touch("trn/bvh/trn_2022_v0_001.bvh");
  tree.touch("val/wav/val_2022_v0_005.wav");

  const TakeScan result = scan(tree);
  REQUIRE(takeNames(result) == std::vector<std::string>{"trn_2022_v0_000", "trn_2022_v0_001"});
  const Take& first = result.takes[0];
  CHECK(first.scheme == TakeScheme::Genea2022);
  REQUIRE(roles(first) == std::vector<std::string>{"speaker"});
  CHECK(first.participants[0].wav == tree / "trn/wav/trn_2022_v0_000.wav");
  CHECK(first.participants[0].tsv == tree / "trn/tsv/trn_2022_v0_000.tsv");
  CHECK(first.participants[0].fingers == FingerCapture::Unknown);
  CHECK_FALSE(result.takes[1].participants.at(0).wav);
  CHECK(relative(tree, result.unpaired) == std::vector<std::string>{"val/wav/val_2022_v0_005.wav"});
}

TEST_CASE("Other names pair by stem in one folder or in bvh and wav siblings") {
  TempTree tree;
  const auto clip = tree.touch("other/Clip.bvh");
  const auto clipWav = tree.touch("other/clip.wav");
  const auto walk = tree.touch("set/bvh/walk.bvh");
  const auto walkWav = tree.touch("set/wav/walk.wav");
  const auto lonely = tree.touch("lonely.bvh");
  tree.touch("orphan.wav");
  tree.touch("set/wav/run.wav");
  tree.touch("elsewhere/walk.wav");
  tree.touch(".hidden.bvh");
  tree.touch(".cache/take1_noFingers_deep1_scale_local.bvh");
  tree.touch("readme.md");

  const TakeScan result = scan(tree);
  REQUIRE(takeNames(result) == std::vector<std::string>{"Clip", "lonely", "walk"});
  for (const Take& take : result.takes) {
    CHECK(take.scheme == TakeScheme::Stem);
    CHECK(roles(take) == std::vector<std::string>{"speaker"});
  }
  CHECK(result.takes[0].participants[0].bvh == clip);
  CHECK(result.takes[0].participants[0].wav == clipWav);
  CHECK(result.takes[1].participants[0].bvh == lonely);
  CHECK_FALSE(result.takes[1].participants[0].wav);
  CHECK(result.takes[2].participants[0].bvh == walk);
  CHECK(result.takes[2].participants[0].wav == walkWav);
  CHECK(relative(tree, result.unpaired) ==
        std::vector<std::string>{"elsewhere/walk.wav", "orphan.wav", "set/wav/run.wav"});
}

TEST_CASE("A mixed tree keeps each scheme and sorts takes naturally") {
  TempTree tree;
  tree.touch("twh/take100_noFingers_deep1_scale_local.bvh");
  tree.touch("twh/take10_noFingers_deep1_scale_local.bvh");
  tree.touch("twh/take9_noFingers_deep1_scale_local.bvh");
  tree.touch("twh/take9_noFingers_deep1_scale_local.wav");
  tree.touch("genea/trn/main-agent/bvh/trn_2023_v0_010_main-agent.bvh");
  tree.touch("genea/trn/main-agent/bvh/trn_2023_v0_002_main-agent.bvh");
  tree.touch("g22/trn/bvh/trn_2022_v0_003.bvh");
  tree.touch("misc/motion.bvh");

  const TakeScan result = scan(tree);
  CHECK(takeNames(result) == std::vector<std::string>{"motion", "take9", "take10", "take100",
                                                      "trn_2022_v0_003", "trn_2023_v0_002",
                                                      "trn_2023_v0_010"});
  CHECK(takeNamed(result, "take9").participants.at(0).wav ==
        tree / "twh/take9_noFingers_deep1_scale_local.wav");
  CHECK(takeNamed(result, "trn_2022_v0_003").scheme == TakeScheme::Genea2022);
  CHECK(takeNamed(result, "trn_2023_v0_010").scheme == TakeScheme::Genea2023);
  CHECK(takeNamed(result, "motion").scheme == TakeScheme::Stem);
  CHECK(result.unpaired.empty());
}

TEST_CASE("naturalLess orders digit runs by value and is total") {
  CHECK(twh::naturalLess("take2", "take10"));
  CHECK_FALSE(twh::naturalLess("take10", "take2"));
  CHECK(twh::naturalLess("take9_deep1", "take10_deep1"));
  CHECK(twh::naturalLess("Take2", "take3"));
  CHECK(twh::naturalLess("a", "ab"));
  CHECK(twh::naturalLess("x007", "x8"));
  CHECK(twh::naturalLess("x7", "x007") != twh::naturalLess("x007", "x7"));
  CHECK(twh::naturalLess("B", "a") == false);
  CHECK(twh::naturalLess("A", "a") != twh::naturalLess("a", "A"));
  CHECK_FALSE(twh::naturalLess("same", "same"));
  std::vector<std::string> names{"take100", "take10", "Take1", "take2", "take1"};
  std::sort(names.begin(), names.end(), twh::naturalLess);
  CHECK(names == std::vector<std::string>{"Take1", "take1", "take2", "take10", "take100"});
}

TEST_CASE("Scanning a missing folder or a file is refused with the path") {
  TempTree tree;
  const fs::path missing = tree / "no-such-folder";
  auto result = twh::scanTakes(missing);
  REQUIRE_FALSE(result.ok());
  CHECK(result.error().file == missing.string());
  CHECK(result.error().text() == missing.string() + ": no such folder");

  const fs::path file = tree.touch("take1_noFingers_deep1_scale_local.bvh");
  auto notFolder = twh::scanTakes(file);
  REQUIRE_FALSE(notFolder.ok());
  CHECK(notFolder.error().text() == file.string() + ": not a folder");
}

TEST_CASE("Folder links are not followed, so a link loop ends") {
  TempTree tree;
  tree.touch("data/take1_noFingers_deep1_scale_local.bvh");
  fs::create_directory_symlink(tree.root(), tree / "data/loop");
  fs::create_directory_symlink(tree / "data", tree / "alias");
  const auto linkedFile = tree / "linked.bvh";
  fs::create_symlink(tree / "data/take1_noFingers_deep1_scale_local.bvh", linkedFile);

  const TakeScan result = scan(tree);
  REQUIRE(takeNames(result) == std::vector<std::string>{"linked", "take1"});
  CHECK(result.takes[0].participants.at(0).bvh == linkedFile);
  REQUIRE(result.warnings.size() == 1);
  CHECK(result.warnings[0].find("2 symbolic links to folders were not followed") !=
        std::string::npos);
}

TEST_CASE("The depth limit and the entry cap stop the walk with a warning") {
  TempTree tree;
  std::string deep;
  for (int level = 0; level < 5; ++level)
    deep += std::string("d") + std::to_string(level) + "/";
  tree.touch(deep + "deep.bvh");
  tree.touch("d0/shallow.bvh");

  const TakeScan limited = scan(tree, {.maxDepth = 3, .maxEntries = 1000});
  CHECK(takeNames(limited) == std::vector<std::string>{"shallow"});
  REQUIRE(limited.warnings.size() == 1);
  CHECK(limited.warnings[0].find("more than 3 levels deep") != std::string::npos);
  CHECK(takeNames(scan(tree)) == std::vector<std::string>{"deep", "shallow"});

  TempTree many;
  for (int i = 0; i < 20; ++i)
    many.touch("clip" + std::to_string(i) + ".bvh");
  const TakeScan capped = scan(many, {.maxDepth = 16, .maxEntries = 5});
  CHECK(capped.takes.size() == 5);
  REQUIRE(capped.warnings.size() == 1);
  CHECK(capped.warnings[0].find("scan stopped after 5 entries") != std::string::npos);
}

TEST_CASE("An unreadable sub-folder is skipped with a warning") {
  TempTree tree;
  tree.touch("open/take1_noFingers_deep1_scale_local.bvh");
  tree.touch("closed/take2_noFingers_deep1_scale_local.bvh");
  fs::permissions(tree / "closed", fs::perms::none);
  std::error_code probe;
  fs::directory_iterator{tree / "closed", probe};
  const bool enforced = bool(probe);

  const TakeScan result = scan(tree);
  fs::permissions(tree / "closed", fs::perms::owner_all);
  if (enforced) {
    CHECK(takeNames(result) == std::vector<std::string>{"take1"});
    REQUIRE(result.warnings.size() == 1);
    CHECK(result.warnings[0].find("cannot list folder") != std::string::npos);
  } else {
    // Only the scan completing can be checked here.
    CHECK(takeNames(result) == std::vector<std::string>{"take1", "take2"});
    TWH_SKIP("permissions are not enforced for this user (root)");
  }
}

TEST_CASE("Unreadable metadata leaves fingers unknown and warns") {
  TempTree tree;
  tree.touch("trn/main-agent/bvh/trn_2023_v0_000_main-agent.bvh");
  fs::create_directories(tree / "trn/metadata.csv");
  const TakeScan withFolder = scan(tree);
  REQUIRE(withFolder.takes.size() == 1);
  CHECK(withFolder.takes[0].participants.at(0).fingers == FingerCapture::Unknown);
  CHECK(withFolder.warnings.empty());

  fs::remove(tree / "trn/metadata.csv");
  tree.touch("trn/metadata.csv", std::string(5u << 20, 'x'));
  const TakeScan tooLarge = scan(tree);
  CHECK(tooLarge.takes.at(0).participants.at(0).fingers == FingerCapture::Unknown);
  REQUIRE(tooLarge.warnings.size() == 1);
  CHECK(tooLarge.warnings[0].find("metadata.csv: metadata is") != std::string::npos);
}
