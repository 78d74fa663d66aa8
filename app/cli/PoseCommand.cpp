#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/motion/ForwardKinematics.h"

#include <iostream>
#include <nlohmann/json.hpp>

namespace twh::cli {

int runPose(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh pose FILE.bvh --frame N [--json]",
      "Prints the world position of every joint at frame N (from 0), in the file's units.",
      {{"frame", "N", "frame index, 0 to frames-1"},
       {"json", "", "print {\"joints\": {\"name\": [x, y, z], ...}}"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() != 1)
    return failUsage("pose expects one BVH file (see twh pose --help)");
  if (!cmd.has("frame")) return failUsage("pose needs --frame N");
  auto file = loadBvhOrReport(cmd.positional()[0]);
  if (!file) return 2;
  const Motion& motion = file->motion;
  std::string error;
  const auto frame = cmd.wholeNumber("frame", 0, motion.frameCount - 1, error);
  if (!frame)
    return failUsage(error + " (the file has " + std::to_string(motion.frameCount) + " frames)");
  const std::vector<Transform> worlds = worldPose(motion, std::size_t(*frame));
  if (cmd.has("json")) {
    nlohmann::ordered_json joints = nlohmann::ordered_json::object();
    for (std::size_t j = 0; j < worlds.size(); ++j) {
      const glm::dvec3 p = worlds[j].translation;
      joints[motion.skeleton.names[j]] = {p.x, p.y, p.z};
    }
    std::cout << nlohmann::ordered_json{{"joints", joints}}.dump(2) << "\n";
    return 0;
  }
  for (std::size_t j = 0; j < worlds.size(); ++j) {
    const glm::dvec3 p = worlds[j].translation;
    std::cout << motion.skeleton.names[j] << " " << p.x << " " << p.y << " " << p.z << "\n";
  }
  return 0;
}

} // namespace twh::cli
