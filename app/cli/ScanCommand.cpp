#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/motion/BvhReader.h"
#include "core/motion/JointRoles.h"
#include "core/takes/TakeScanner.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

namespace twh::cli {

namespace {

nlohmann::ordered_json pathOrNull(const std::optional<std::filesystem::path>& path) {
  return path ? nlohmann::ordered_json(path->string()) : nlohmann::ordered_json(nullptr);
}

/// Finger joints of the participants whose file names say nothing of fingers, by BVH path,
/// from their skeleton (the file's header only); absent where the name decided or the
/// header did not read. A skeleton without finger joints has no finger capture: those
/// become Excluded.
std::map<std::string, long> readFingerJoints(TakeScan& scan) {
  std::map<std::string, long> out;
  for (Take& take : scan.takes)
    for (TakeParticipant& participant : take.participants) {
      if (participant.fingers != FingerCapture::Unknown) continue;
      auto skeleton = readBvhSkeleton(participant.bvh);
      if (!skeleton) continue;
      // The roles file beside the take where it reads; inference alone where it does not.
      auto roles = loadJointRoles(*skeleton, participant.bvh.string());
      const std::size_t joints =
          (roles ? *roles : inferJointRoles(*skeleton)).fingerJoints().size();
      out[participant.bvh.string()] = long(joints);
      if (joints == 0) participant.fingers = FingerCapture::Excluded;
    }
  return out;
}

nlohmann::ordered_json fingersJson(FingerCapture fingers) {
  if (fingers == FingerCapture::Unknown) return nullptr;
  return fingers == FingerCapture::Included;
}

const char* fingersWord(FingerCapture fingers) {
  switch (fingers) {
  case FingerCapture::Included:
    return "yes";
  case FingerCapture::Excluded:
    return "no";
  case FingerCapture::Unknown:
    return "unknown";
  }
  return "unknown";
}

using FingerJoints = std::map<std::string, long>;

nlohmann::ordered_json fingerJointsJson(const FingerJoints& joints,
                                        const TakeParticipant& participant) {
  const auto it = joints.find(participant.bvh.string());
  return it == joints.end() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(it->second);
}

void printJson(const TakeScan& scan, const FingerJoints& joints) {
  nlohmann::ordered_json takes = nlohmann::ordered_json::array();
  for (const Take& take : scan.takes) {
    nlohmann::ordered_json participants = nlohmann::ordered_json::array();
    for (const TakeParticipant& participant : take.participants)
      participants.push_back({{"role", participant.role},
                              {"bvh", participant.bvh.string()},
                              {"wav", pathOrNull(participant.wav)},
                              {"tsv", pathOrNull(participant.tsv)},
                              {"fingers", fingersJson(participant.fingers)},
                              {"finger_joints", fingerJointsJson(joints, participant)}});
    takes.push_back(
        {{"name", take.name}, {"scheme", schemeName(take.scheme)}, {"participants", participants}});
  }
  nlohmann::ordered_json unpaired = nlohmann::ordered_json::array();
  for (const auto& path : scan.unpaired)
    unpaired.push_back(path.string());
  const nlohmann::ordered_json out = {{"takes", takes}, {"unpaired", unpaired}};
  // File names need not be UTF-8; replace what is not rather than fail.
  std::cout << out.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << "\n";
}

void printText(const TakeScan& scan, const FingerJoints& joints,
               const std::filesystem::path& folder) {
  std::size_t nameWidth = 0;
  std::size_t schemeWidth = 0;
  for (const Take& take : scan.takes) {
    nameWidth = std::max(nameWidth, take.name.size());
    schemeWidth = std::max(schemeWidth, std::string(schemeName(take.scheme)).size());
  }
  for (const Take& take : scan.takes) {
    std::string line = take.name;
    line.resize(nameWidth + 2, ' ');
    line += schemeName(take.scheme);
    line.resize(nameWidth + 2 + schemeWidth, ' ');
    for (const TakeParticipant& participant : take.participants) {
      line += "  " + participant.role + " (audio " + (participant.wav ? "yes" : "no");
      if (participant.tsv) line += ", transcript yes";
      line += std::string(", fingers ") + fingersWord(participant.fingers);
      if (const auto it = joints.find(participant.bvh.string()); it != joints.end())
        line += " (" + std::to_string(it->second) + " finger joints)";
      line += ")";
    }
    std::cout << line << "\n";
  }
  if (!scan.unpaired.empty()) {
    std::cout << "unpaired:\n";
    for (const auto& path : scan.unpaired)
      std::cout << "  " << path.lexically_relative(folder).string() << "\n";
  }
  std::cout << scan.takes.size() << (scan.takes.size() == 1 ? " take, " : " takes, ")
            << scan.unpaired.size()
            << (scan.unpaired.size() == 1 ? " unpaired file" : " unpaired files") << "\n";
}

} // namespace

int runScan(const std::vector<std::string>& args) {
  CommandLine cli("twh scan DIR [--json]",
                  "Finds the takes in DIR and its sub-folders by file name: pairs each BVH with\n"
                  "its WAV and TSV by the TWH and GENEA naming schemes, else by the same file\n"
                  "name in one folder or in bvh/ wav/ tsv/ sibling folders, and lists the WAV\n"
                  "and TSV files no BVH claimed. Folder links are not followed. Where the names\n"
                  "say nothing of fingers, the BVH's skeleton (its header) gives the number of\n"
                  "finger joints; a skeleton without any has no finger capture.",
                  {{"json", "", "print the takes as JSON instead of one line per take"}});
  if (auto error = cli.parse(args)) return failUsage(*error);
  if (cli.helpRequested()) {
    std::cout << cli.helpText();
    return 0;
  }
  if (cli.positional().size() != 1) return failUsage("scan expects one folder (see --help)");
  const std::filesystem::path folder = cli.positional().front();
  Result<TakeScan> scan = scanTakes(folder);
  if (!scan) return failUsage(scan.error().text());
  for (const std::string& warning : scan->warnings)
    std::cerr << "twh: warning: " << warning << "\n";
  const FingerJoints joints = readFingerJoints(*scan);
  if (cli.has("json"))
    printJson(*scan, joints);
  else
    printText(*scan, joints, folder);
  return 0;
}

} // namespace twh::cli
