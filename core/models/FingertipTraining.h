#pragma once

#include "core/Error.h"
#include "core/models/FingerModel.h"
#include "core/synthesis/FingerEncoding.h"
#include "core/synthesis/Normalisation.h"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace twh {

/// Turns on `model`'s fingertip-position loss (FingertipLoss.h) with `weight`, the chains'
/// offsets read from the skeleton of `bvh` (a training take) at its first frame, and the
/// training set's distal axes and output normalisation. Returns what the training summary
/// records: {"weight", "skeleton" (the take's file name), "joint_offsets" {joint: [x, y,
/// z]}, "tip_offsets" {last joint: [x, y, z]}} in cm. Refuses an unreadable take, a skeleton
/// without the finger chains and a model without the loss (every architecture but the TCN).
Result<nlohmann::ordered_json> enableFingertipLoss(FingerModel& model, double weight,
                                                   const std::filesystem::path& bvh,
                                                   const DistalAxes& axes,
                                                   const Normalisation& outputs);

} // namespace twh
