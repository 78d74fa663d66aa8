#include "core/models/Synthesize.h"

#include "core/synthesis/FingerWriter.h"

namespace twh {

Result<Motion> synthesizeFingers(FingerSynthesizer& synthesizer, const Motion& take,
                                 const FeatureTrack* audio10, std::uint64_t seed,
                                 const std::string& file) {
  auto frames = extractTakeFrames(take, audio10, file);
  if (!frames) return frames.error();
  if (frames->frames == 0) return Error{file, 0, "the take has no frames"};
  synthesizer.inputs.normalise(frames->inputs);
  std::vector<float> outputs = synthesizer.model->synthesize(frames->inputs, frames->frames, seed);
  synthesizer.outputs.denormalise(outputs, kOutputDim);
  const auto rotations =
      decodeFingerRotations(outputs, kOutputDim, frames->frames, synthesizer.axes);
  return writeFingerRotations(take, rotations, frames->frames);
}

} // namespace twh
