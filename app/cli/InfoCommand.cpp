#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/motion/FingerDetection.h"

#include <iostream>
#include <nlohmann/json.hpp>

namespace twh::cli {

int runInfo(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh info FILE.bvh [--json] [--roles FILE]",
      "Prints the joints, channels, frames, frame rate, duration and whether the take\n"
      "carries finger motion (finger joints, whatever their names, that move).",
      {{"json", "",
        "print one JSON object: joints, channels, frames, fps, duration_s, has_fingers, "
        "finger_joints"},
       {"roles", "FILE", "roles file overriding the inferred joint roles (see twh skeleton)"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() != 1)
    return failUsage("info expects one BVH file (see twh info --help)");
  auto file = loadBvhOrReport(cmd.positional()[0]);
  if (!file) return 2;
  const Motion& motion = file->motion;
  const auto roles =
      loadRolesOrReport(motion.skeleton, cmd.positional()[0], cmd.value("roles").value_or(""));
  if (!roles) return 2;
  const FingerStatus fingers = detectFingers(motion, *roles);
  if (cmd.has("json")) {
    nlohmann::ordered_json out;
    out["joints"] = motion.skeleton.jointCount();
    out["channels"] = motion.skeleton.channelCount;
    out["frames"] = motion.frameCount;
    out["fps"] = motion.fps();
    out["duration_s"] = motion.durationSeconds();
    out["has_fingers"] = fingers.hasFingers();
    out["finger_joints"] = fingers.jointCount;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::cout << "file:        " << cmd.positional()[0] << "\n"
            << "joints:      " << motion.skeleton.jointCount() << " ("
            << motion.skeleton.endSites.size() << " end sites)\n"
            << "channels:    " << motion.skeleton.channelCount << "\n"
            << "frames:      " << motion.frameCount << "\n"
            << "fps:         " << motion.fps() << "\n"
            << "duration:    " << motion.durationSeconds() << " s\n"
            << "has fingers: " << (fingers.hasFingers() ? "yes" : "no");
  if (!fingers.present())
    std::cout << " (no finger joints)";
  else if (!fingers.hasFingers())
    std::cout << " (" << fingers.jointCount << " finger joints keep a fixed pose)";
  else
    std::cout << " (" << fingers.jointCount << " finger joints, range " << fingers.rangeDegrees
              << " degrees)";
  std::cout << "\n";
  return 0;
}

} // namespace twh::cli
