#pragma once

#include "core/Error.h"
#include "core/models/FingerModel.h"
#include "core/synthesis/FingerEncoding.h"
#include "core/synthesis/Normalisation.h"

#include <filesystem>
#include <memory>
#include <string>

// The model file (*.twhm), one versioned binary file of our own format, never code:
//   bytes 0-7   magic "TWHMODEL"
//   bytes 8-11  format version, uint32 little-endian (kModelFileVersion)
//   bytes 12-19 length of the header, uint64 little-endian
//   header      UTF-8 JSON: architecture, preset, sizes, parameters, layout (input and
//               output names, finger joints, distal axes, pipeline version), normalisation,
//               training summary, and "tensors": [{name, shape, offset, count}] with
//               "data_bytes" and "data_fnv1a" (FNV-1a 64 of the data, hex)
//   data        every tensor as raw float32 little-endian, in header order

namespace twh {

inline constexpr std::uint32_t kModelFileVersion = 1;

/// A trained model with everything inference needs: the network, the distal axes and
/// both normalisations, and the training summary (a JSON object as text, kept verbatim).
struct FingerSynthesizer {
  std::unique_ptr<FingerModel> model;
  DistalAxes axes{};
  Normalisation inputs;
  Normalisation outputs;
  std::string trainingJson = "{}";
};

/// Writes the file atomically. Fails on I/O errors, naming the file.
Result<Done> saveModelFile(const std::filesystem::path& path, FingerSynthesizer& synthesizer);

/// Reads and checks everything: magic, version (an older or newer one is refused with both
/// numbers), header JSON, architecture and preset, sizes equal to the preset's, layout
/// names equal to this build's pipeline, normalisation sizes and finite positive stds,
/// unit distal axes, every tensor of the architecture with its shape and nothing else,
/// data size (truncation) and checksum. Never executes anything from the file.
Result<FingerSynthesizer> loadModelFile(const std::filesystem::path& path);

/// The header of a model file as JSON text, for `twh model FILE --json` (same checks
/// as loadModelFile except the tensor data).
Result<std::string> readModelHeader(const std::filesystem::path& path);

} // namespace twh
