#pragma once

#include "core/synthesis/FingerChains.h"
#include "core/synthesis/FingerEncoding.h"
#include "core/synthesis/Normalisation.h"

namespace twh {

/// The optional fingertip-position (IK) loss of the main paper for the TCN: weight * the
/// mean over fingertips of the squared distance (cm^2) between the fingertips of the
/// decoded outputs and of the decoded targets, both through forward kinematics of the
/// finger chains in the wrist frame. Decoding needs the output normalisation and the
/// distal axes; the chains' offsets come from the training skeleton.
struct FingertipLoss {
  double weight = 0.0; ///< > 0
  SynthesisLayout layout;
  FingerChains chains;
  DistalAxes axes;
  Normalisation outputs; ///< of layout.outputDim() values
};

} // namespace twh
