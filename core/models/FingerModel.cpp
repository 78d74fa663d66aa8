#include "core/models/FingerModel.h"

#include "core/models/Architectures.h"

namespace twh {

std::size_t FingerModel::parameterCount() {
  std::size_t total = 0;
  for (const ParameterView& p : parameters())
    total += p.count;
  return total;
}

std::optional<std::string> FingerModel::useFingertipLoss(const FingertipLoss&) {
  return std::string("the fingertip-position loss is for the TCN only, not ") +
         architectureName(spec().architecture);
}

std::unique_ptr<FingerModel> createFingerModel(const ModelSpec& spec, std::uint64_t seed) {
  switch (spec.architecture) {
  case Architecture::Tcn:
    return makeTcnModel(spec, seed);
  case Architecture::Lstm:
    return makeLstmModel(spec, seed);
  case Architecture::Vrnn:
    return makeVrnnModel(spec, seed);
  }
  return nullptr;
}

} // namespace twh
