#include "core/models/FingertipTraining.h"

#include "core/models/FingertipLoss.h"
#include "core/motion/BvhReader.h"

namespace twh {

Result<nlohmann::ordered_json> enableFingertipLoss(FingerModel& model, double weight,
                                                   const std::filesystem::path& bvh,
                                                   const DistalAxes& axes,
                                                   const Normalisation& outputs) {
  auto take = readBvh(bvh);
  if (!take) return take.error();
  auto layout = loadSynthesisLayout(take->motion.skeleton, bvh.string());
  if (!layout) return layout.error();
  auto chains = readFingerChains(take->motion, *layout, bvh.string());
  if (!chains) return chains.error();
  if (auto refused = model.useFingertipLoss({weight, *layout, *chains, axes, outputs}))
    return Error{"", 0, *refused};
  const std::vector<std::string>& names = layout->fingerNames;
  nlohmann::ordered_json joints, tips;
  for (std::size_t i = 0; i < names.size(); ++i)
    joints[names[i]] = {chains->joints[i].x, chains->joints[i].y, chains->joints[i].z};
  for (std::size_t c = 0; c < layout->chains.size(); ++c) {
    const FingerChainRange& chain = layout->chains[c];
    const glm::dvec3& tip = chains->tips[c];
    tips[names[chain.first + chain.count - 1]] = {tip.x, tip.y, tip.z};
  }
  return nlohmann::ordered_json{{"weight", weight},
                                {"skeleton", bvh.filename().string()},
                                {"joint_offsets", joints},
                                {"tip_offsets", tips}};
}

} // namespace twh
