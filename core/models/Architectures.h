#pragma once

#include "core/models/FingerModel.h"

#include <cstdint>
#include <memory>

// Constructors of the three architectures, each defined in its own libtorch file, declared
// without torch so that the factory compiles quickly.

namespace twh {

std::unique_ptr<FingerModel> makeTcnModel(const ModelSpec& spec, std::uint64_t seed);
std::unique_ptr<FingerModel> makeLstmModel(const ModelSpec& spec, std::uint64_t seed);
std::unique_ptr<FingerModel> makeVrnnModel(const ModelSpec& spec, std::uint64_t seed);

} // namespace twh
