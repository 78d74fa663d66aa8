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
  auto chains = readFingerChains(take->motion, bvh.string());
  if (!chains) return chains.error();
  if (auto refused = model.useFingertipLoss({weight, *chains, axes, outputs}))
    return Error{"", 0, *refused};
  const std::vector<std::string> names = fingerJointNames();
  nlohmann::ordered_json joints, tips;
  for (std::size_t i = 0; i < kFingerJointCount; ++i)
    joints[names[i]] = {chains->joints[i].x, chains->joints[i].y, chains->joints[i].z};
  for (std::size_t hand = 0; hand < 2; ++hand)
    for (std::size_t c = 0; c < kChainLast.size(); ++c) {
      const glm::dvec3& tip = chains->tips[hand * kChainLast.size() + c];
      tips[names[hand * 16 + std::size_t(kChainLast[c])]] = {tip.x, tip.y, tip.z};
    }
  return nlohmann::ordered_json{{"weight", weight},
                                {"skeleton", bvh.filename().string()},
                                {"joint_offsets", joints},
                                {"tip_offsets", tips}};
}

} // namespace twh
