#include "core/synthesis/SynthesisLayout.h"

#include "core/motion/FingerDetection.h"

namespace twh {

Result<SkeletonJoints> findSkeletonJoints(const Skeleton& skeleton, const std::string& file) {
  SkeletonJoints joints;
  auto find = [&](const std::string& name, int& out) -> bool {
    out = skeleton.find(name);
    return out >= 0;
  };
  for (std::size_t i = 0; i < kUpperBodyCount; ++i)
    if (!find(kUpperBodyJoints[i], joints.upperBody[i]))
      return Error{file, 0,
                   std::string("skeleton lacks joint '") + kUpperBodyJoints[i] +
                       "' needed for finger synthesis"};
  const std::vector<std::string> fingers = fingerJointNames();
  for (std::size_t i = 0; i < kFingerJointCount; ++i)
    if (!find(fingers[i], joints.fingers[i]))
      return Error{file, 0, "skeleton lacks finger joint '" + fingers[i] + "'"};
  find("b_head", joints.head);
  find("b_l_wrist", joints.leftWrist);
  find("b_r_wrist", joints.rightWrist);
  return joints;
}

std::vector<std::string> fingerJointNames() {
  std::vector<std::string> names;
  for (char side : {'l', 'r'})
    for (const std::string& name : TwhFingerJoints::names(side))
      names.push_back(name);
  return names;
}

std::vector<std::string> outputNames() {
  const std::vector<std::string> fingers = fingerJointNames();
  std::vector<std::string> names;
  for (std::size_t hand = 0; hand < 2; ++hand) {
    for (int k : kProximalFingers)
      for (const char* c : {".w", ".x", ".y", ".z"})
        names.push_back(fingers[hand * 16 + std::size_t(k)] + c);
    for (int k : kDistalFingers)
      names.push_back(fingers[hand * 16 + std::size_t(k)] + ".angle");
  }
  for (std::size_t i = 0; i < kFingerValueDim; ++i)
    names.push_back("d." + names[i]);
  return names;
}

std::vector<std::string> inputNames() {
  std::vector<std::string> names;
  for (const char* joint : kUpperBodyJoints)
    for (const char* c : {".w", ".x", ".y", ".z"})
      names.push_back(std::string(joint) + c);
  for (std::size_t i = 0; i < kUpperBodyCount * 4; ++i)
    names.push_back("d." + names[i]);
  for (const char* side : {"head>l_wrist", "head>r_wrist"})
    for (const char* c : {".tx", ".ty", ".tz", ".qw", ".qx", ".qy", ".qz"})
      names.push_back(std::string(side) + c);
  names.push_back("loudness");
  names.push_back("alpha_ratio");
  return names;
}

} // namespace twh
