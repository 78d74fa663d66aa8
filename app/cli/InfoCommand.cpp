#include <iostream>

#include <nlohmann/json.hpp>

#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/motion/FingerDetection.h"

namespace twh::cli {

int runInfo(const std::vector<std::string>& args) {
  CommandLine cmd("twh info FILE.bvh [--json]",
                  "Prints the joints, channels, frames, frame rate, duration and whether the take\n"
                  "carries finger motion (the TWH finger joints exist and move).",
                  {{"json", "", "print one JSON object: joints, channels, frames, fps, duration_s, has_fingers"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() != 1) return failUsage("info expects one BVH file (see twh info --help)");
  auto file = loadBvhOrReport(cmd.positional()[0]);
  if (!file) return 2;
  const Motion& motion = file->motion;
  const FingerStatus fingers = detectFingers(motion);
  if (cmd.has("json")) {
    nlohmann::ordered_json out;
    out["joints"] = motion.skeleton.jointCount();
    out["channels"] = motion.skeleton.channelCount;
    out["frames"] = motion.frameCount;
    out["fps"] = motion.fps();
    out["duration_s"] = motion.durationSeconds();
    out["has_fingers"] = fingers.hasFingers();
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "file:        " << cmd.positional()[0] << "\n"
            << "joints:      " << motion.skeleton.jointCount() << " (" << motion.skeleton.endSites.size()
            << " end sites)\n"
            << "channels:    " << motion.skeleton.channelCount << "\n"
            << "frames:      " << motion.frameCount << "\n"
            << "fps:         " << motion.fps() << "\n"
            << "duration:    " << motion.durationSeconds() << " s\n"
            << "has fingers: " << (fingers.hasFingers() ? "yes" : "no");
  if (!fingers.present) std::cout << " (no TWH finger joints)";
  else if (!fingers.hasFingers()) std::cout << " (finger joints keep a fixed pose)";
  std::cout << "\n";
  return 0;
}

} // namespace twh::cli
