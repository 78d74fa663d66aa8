#pragma once

#include "core/Error.h"
#include "core/models/ModelSpec.h"
#include "core/synthesis/FingerEncoding.h"
#include "core/synthesis/Normalisation.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

// The model file (*.twhm), one versioned binary file of our own format, never code:
//   bytes 0-7   magic "TWHMODEL"
//   bytes 8-11  format version, uint32 little-endian (kModelFileVersion)
//   bytes 12-19 length of the header, uint64 little-endian
//   header      UTF-8 JSON: architecture, preset, sizes, parameters, layout (input and
//               output names, finger joints, distal axes, pipeline version), the training
//               skeleton (version 2: "skeleton": {"joints": [{name, parent, offset, role,
//               side, finger, segment}], "end_sites": [{parent, offset}]}, its bind pose and
//               roles; a file without it, as every version 1 file, was trained on the TWH
//               skeleton), normalisation, training summary, and "tensors": [{name, shape,
//               offset, count}] with "data_bytes" and "data_fnv1a" (FNV-1a 64 of the data, hex)
//   data        every tensor as raw float32 little-endian, in header order
// This part is torch-free (it is what the model-file fuzzer runs); ModelFile.h binds the
// tensor table to a network.

namespace twh {

/// The version this build writes; it reads every version from 1 up to it.
inline constexpr std::uint32_t kModelFileVersion = 2;

/// One entry of the tensor table: the parameter's name and shape, and where its `count`
/// float32 values start in the data section (`offset` in bytes).
struct ModelTensor {
  std::string name;
  std::vector<std::int64_t> shape;
  std::size_t offset = 0;
  std::size_t count = 0;
  bool operator==(const ModelTensor&) const = default;
};

/// Everything a model file holds: the spec of its network, the training skeleton and its
/// layout, distal axes, both normalisations, the training summary (a JSON object as text,
/// kept verbatim), the tensor table and the data section the table points into.
struct ModelFileContents {
  ModelSpec spec;
  SynthesisSkeleton skeleton = twhSynthesisSkeleton();
  DistalAxes axes{};
  Normalisation inputs;
  Normalisation outputs;
  std::string trainingJson = "{}";
  std::vector<ModelTensor> tensors;
  std::string data;
};

/// The bytes of a model file holding `contents` (version 1 without a skeleton when its
/// skeleton is the TWH skeleton, else kModelFileVersion with it), whose tensors lie one after
/// another in `data` in table order (the header's parameter count, data size and checksum are
/// computed here). A training summary that is not a JSON object is written as {}.
std::string encodeModelFile(const ModelFileContents& contents);

/// Parses and checks a whole model file, naming `file` in errors: magic, version (a newer
/// one is refused with both numbers), header JSON and the type of every field,
/// architecture and preset, the skeleton (unique names, parents before children, finite
/// offsets, known roles, a layout), sizes equal to the preset's, layout names equal to the
/// skeleton's layout and pipeline version equal to this build's, normalisation sizes and finite
/// positive stds, unit distal axes, a training object, a tensor table of unique names with positive
/// shapes whose tensors follow one another and fill the data exactly, the parameter count, the data
/// size (truncation) and the checksum. Whether the tensors are those of the architecture is checked
/// when binding them (loadModelFile). Never executes anything from the file.
Result<ModelFileContents> decodeModelFile(std::string bytes, const std::string& file);

/// decodeModelFile on the bytes of `path`; refuses a file that cannot be read.
Result<ModelFileContents> readModelFile(const std::filesystem::path& path);

} // namespace twh
