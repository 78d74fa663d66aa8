#include "app/cli/BvhInput.h"
#include "app/cli/CommandLine.h"
#include "app/cli/Commands.h"
#include "core/motion/JointRoles.h"

#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

namespace twh::cli {

int runSkeleton(const std::vector<std::string>& args) {
  CommandLine cmd(
      "twh skeleton FILE.bvh [--json] [--roles FILE]",
      "Prints what each joint is (role, side, finger and segment from the hand) and where it\n"
      "came from: the chain (topology and bind pose), the joint's name, or a roles file\n"
      "(FILE.bvh.roles.json beside the take, or --roles). Then where the body stands: up and\n"
      "forward directions, file units per centimetre, and the floor height from the motion.",
      {{"json", "", "print one JSON object (the format roles files use)"},
       {"roles", "FILE", "roles file overriding the inferred roles"}});
  if (auto error = cmd.parse(args)) return failUsage(*error);
  if (cmd.helpRequested()) return std::cout << cmd.helpText(), 0;
  if (cmd.positional().size() != 1)
    return failUsage("skeleton expects one BVH file (see twh skeleton --help)");
  auto file = loadBvhOrReport(cmd.positional()[0]);
  if (!file) return 2;
  auto roles = loadRolesOrReport(file->motion.skeleton, cmd.positional()[0],
                                 cmd.value("roles").value_or(""));
  if (!roles) return 2;
  const Skeleton& skeleton = file->motion.skeleton;
  const double floor = groundHeight(file->motion, *roles);
  if (cmd.has("json")) {
    nlohmann::ordered_json out;
    out["joints"] = nlohmann::ordered_json::array();
    for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
      const JointRoleInfo& info = roles->joints[j];
      nlohmann::ordered_json joint;
      joint["name"] = skeleton.names[j];
      joint["role"] = roleName(info.role);
      joint["side"] = sideName(info.side);
      joint["finger"] = info.role == JointRole::Finger
                            ? nlohmann::ordered_json(fingerName(info.finger))
                            : nullptr;
      joint["segment"] =
          info.role == JointRole::Finger ? nlohmann::ordered_json(info.segment) : nullptr;
      joint["source"] = sourceName(info.source);
      out["joints"].push_back(joint);
    }
    out["fingers"] = {{"left", roles->fingerJointCount(kLeft)},
                      {"right", roles->fingerJointCount(kRight)}};
    out["up"] = {roles->up.x, roles->up.y, roles->up.z};
    out["forward"] = {roles->forward.x, roles->forward.y, roles->forward.z};
    out["unit_cm"] = roles->unitPerCm;
    out["floor"] = floor;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::size_t width = 5;
  for (const std::string& name : skeleton.names)
    width = std::max(width, name.size());
  std::printf("%-*s  %-9s  %-6s  %-6s  %-7s  %s\n", int(width), "joint", "role", "side", "finger",
              "segment", "source");
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const JointRoleInfo& info = roles->joints[j];
    const bool finger = info.role == JointRole::Finger;
    std::printf("%-*s  %-9s  %-6s  %-6s  %-7s  %s\n", int(width), skeleton.names[j].c_str(),
                std::string(roleName(info.role)).c_str(), std::string(sideName(info.side)).c_str(),
                finger ? std::string(fingerName(info.finger)).c_str() : "-",
                finger ? std::to_string(info.segment).c_str() : "-",
                std::string(sourceName(info.source)).c_str());
  }
  std::printf("\nfingers:  %zu left, %zu right\n", roles->fingerJointCount(kLeft),
              roles->fingerJointCount(kRight));
  std::string lacks;
  for (const std::string& part : roles->missingParts())
    lacks += (lacks.empty() ? "" : ", ") + part;
  std::printf("lacks:    %s\n", lacks.empty() ? "nothing of a whole body" : lacks.c_str());
  std::printf("up:       %g %g %g\nforward:  %.3f %.3f %.3f\n", roles->up.x, roles->up.y,
              roles->up.z, roles->forward.x, roles->forward.y, roles->forward.z);
  std::printf("unit:     %.4g file units per cm\nfloor:    %.4g (file units, from the %s)\n",
              roles->unitPerCm, floor,
              roles->feet[0].empty() && roles->feet[1].empty() ? "bind pose: no feet"
                                                               : "feet over the take");
  return 0;
}

} // namespace twh::cli
