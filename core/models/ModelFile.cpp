#include "core/models/ModelFile.h"

#include "core/io/AtomicFile.h"
#include "core/synthesis/FeatureCache.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace twh {

namespace {

using Json = nlohmann::ordered_json;
constexpr char kMagic[8] = {'T', 'W', 'H', 'M', 'O', 'D', 'E', 'L'};
constexpr std::size_t kPreamble = 20;

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i)
    h = (h ^ static_cast<unsigned char>(data[i])) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

std::vector<std::string> distalJointNames() {
  const std::vector<std::string> fingers = fingerJointNames();
  std::vector<std::string> names;
  for (std::size_t hand = 0; hand < 2; ++hand)
    for (int k : kDistalFingers)
      names.push_back(fingers[hand * 16 + std::size_t(k)]);
  return names;
}

Json sizesJson(const ModelSizes& s) {
  return {
      {"hidden", s.hidden}, {"recurrent", s.recurrent}, {"latent", s.latent}, {"layers", s.layers}};
}

Json layoutJson(const DistalAxes& axes) {
  Json layout;
  layout["fps"] = kModelFps;
  layout["pipeline_version"] = kPipelineVersion;
  layout["input_dim"] = kInputDim;
  layout["output_dim"] = kOutputDim;
  layout["upper_body_joints"] =
      std::vector<std::string>(kUpperBodyJoints.begin(), kUpperBodyJoints.end());
  layout["finger_joints"] = fingerJointNames();
  layout["inputs"] = inputNames();
  layout["outputs"] = outputNames();
  Json distal = Json::array();
  const auto names = distalJointNames();
  for (std::size_t i = 0; i < axes.size(); ++i)
    distal.push_back({{"joint", names[i]}, {"axis", {axes[i].x, axes[i].y, axes[i].z}}});
  layout["distal_axes"] = distal;
  return layout;
}

/// Header checks shared by loading and `twh model`; fills the spec on success.
std::optional<std::string> checkHeader(const Json& header, ModelSpec& spec) {
  if (header.value("format", "") != "twh-finger-model")
    return "not a TWH finger model (format field)";
  const auto arch = parseArchitecture(header.value("architecture", ""));
  if (!arch) return "unknown architecture '" + header.value("architecture", "") + "'";
  const auto preset = parsePreset(header.value("preset", ""));
  if (!preset) return "unknown preset '" + header.value("preset", "") + "'";
  spec = makeModelSpec(*arch, *preset);
  if (!header.contains("sizes") || header["sizes"] != sizesJson(spec.sizes))
    return "sizes do not match the " + std::string(presetName(*preset)) + " preset of " +
           architectureName(*arch);
  const Json& layout = header.value("layout", Json::object());
  if (layout.value("pipeline_version", 0u) != kPipelineVersion)
    return "made by pipeline version " + std::to_string(layout.value("pipeline_version", 0u)) +
           ", this build has " + std::to_string(kPipelineVersion);
  if (layout.value("inputs", Json()) != Json(inputNames()))
    return "input layout differs from this build's";
  if (layout.value("outputs", Json()) != Json(outputNames()))
    return "output layout differs from this build's";
  if (layout.value("finger_joints", Json()) != Json(fingerJointNames()))
    return "finger joints differ from this build's";
  return std::nullopt;
}

template <class T>
std::optional<std::string> readFloats(const Json& j, const char* key, std::size_t size,
                                      std::vector<T>& out) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != size)
    return std::string(key) + ": expected " + std::to_string(size) + " numbers";
  out.clear();
  for (const Json& v : j[key]) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      return std::string(key) + ": not a finite number";
    out.push_back(v.get<T>());
  }
  return std::nullopt;
}

struct ParsedFile {
  Json header;
  std::size_t dataOffset = 0;
};

Result<ParsedFile> parseFile(const std::string& bytes, const std::string& file) {
  if (bytes.size() < kPreamble || std::memcmp(bytes.data(), kMagic, 8) != 0)
    return Error{file, 0, "not a TWH model file (bad magic)"};
  std::uint32_t version;
  std::uint64_t headerLength;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&headerLength, bytes.data() + 12, 8);
  if (version > kModelFileVersion)
    return Error{file, 0,
                 "model file version " + std::to_string(version) +
                     " is newer than this build reads (" + std::to_string(kModelFileVersion) +
                     "); update TWH Studio"};
  if (version != kModelFileVersion)
    return Error{file, 0,
                 "model file version " + std::to_string(version) + " is not supported (expected " +
                     std::to_string(kModelFileVersion) + ")"};
  if (headerLength > bytes.size() - kPreamble)
    return Error{file, 0, "truncated model file (header)"};
  ParsedFile parsed;
  parsed.header =
      Json::parse(bytes.begin() + kPreamble,
                  bytes.begin() + std::ptrdiff_t(kPreamble + headerLength), nullptr, false);
  if (parsed.header.is_discarded() || !parsed.header.is_object())
    return Error{file, 0, "model header is not valid JSON"};
  parsed.dataOffset = kPreamble + headerLength;
  return parsed;
}

Result<std::string> readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string(), 0, "cannot open model file"};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes;
}

} // namespace

Result<Done> saveModelFile(const std::filesystem::path& path, FingerSynthesizer& synthesizer) {
  FingerModel& model = *synthesizer.model;
  const ModelSpec& spec = model.spec();
  Json header;
  header["format"] = "twh-finger-model";
  header["version"] = kModelFileVersion;
  header["architecture"] = architectureName(spec.architecture);
  header["preset"] = presetName(spec.preset);
  header["sizes"] = sizesJson(spec.sizes);
  header["parameters"] = model.parameterCount();
  header["layout"] = layoutJson(synthesizer.axes);
  header["normalisation"] = {{"input_mean", synthesizer.inputs.mean},
                             {"input_std", synthesizer.inputs.std},
                             {"output_mean", synthesizer.outputs.mean},
                             {"output_std", synthesizer.outputs.std}};
  Json training = Json::parse(synthesizer.trainingJson, nullptr, false);
  header["training"] = training.is_discarded() ? Json::object() : training;
  std::string data;
  Json tensors = Json::array();
  for (const ParameterView& p : model.parameters()) {
    tensors.push_back(
        {{"name", p.name}, {"shape", p.shape}, {"offset", data.size()}, {"count", p.count}});
    data.append(reinterpret_cast<const char*>(p.data), p.count * sizeof(float));
  }
  header["tensors"] = tensors;
  header["data_bytes"] = data.size();
  header["data_fnv1a"] = hex(fnv1a(data.data(), data.size()));
  const std::string text = header.dump();
  std::string preamble(kMagic, 8);
  const std::uint32_t version = kModelFileVersion;
  const std::uint64_t length = text.size();
  preamble.append(reinterpret_cast<const char*>(&version), 4);
  preamble.append(reinterpret_cast<const char*>(&length), 8);
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  file->write(preamble);
  file->write(text);
  file->write(data);
  return file->commit();
}

namespace {

Result<std::string> readHeaderUnguarded(const std::filesystem::path& path) {
  auto bytes = readAll(path);
  if (!bytes) return bytes.error();
  auto parsed = parseFile(*bytes, path.string());
  if (!parsed) return parsed.error();
  ModelSpec spec;
  if (auto problem = checkHeader(parsed->header, spec)) return Error{path.string(), 0, *problem};
  return parsed->header.dump(2);
}

Result<FingerSynthesizer> loadUnguarded(const std::filesystem::path& path) {
  const std::string file = path.string();
  auto bytes = readAll(path);
  if (!bytes) return bytes.error();
  auto parsed = parseFile(*bytes, file);
  if (!parsed) return parsed.error();
  const Json& header = parsed->header;
  ModelSpec spec;
  if (auto problem = checkHeader(header, spec)) return Error{file, 0, *problem};

  FingerSynthesizer out;
  const Json& norm = header.value("normalisation", Json::object());
  for (auto [key, size, target] : {std::tuple{"input_mean", kInputDim, &out.inputs.mean},
                                   std::tuple{"input_std", kInputDim, &out.inputs.std},
                                   std::tuple{"output_mean", kOutputDim, &out.outputs.mean},
                                   std::tuple{"output_std", kOutputDim, &out.outputs.std}})
    if (auto problem = readFloats(norm, key, size, *target))
      return Error{file, 0, "normalisation " + *problem};
  for (const auto* stds : {&out.inputs.std, &out.outputs.std})
    for (float s : *stds)
      if (!(s > 0.0f)) return Error{file, 0, "normalisation: a standard deviation is not positive"};

  const Json& distal = header["layout"].value("distal_axes", Json::array());
  const auto names = distalJointNames();
  if (!distal.is_array() || distal.size() != out.axes.size())
    return Error{file, 0, "layout: expected " + std::to_string(out.axes.size()) + " distal axes"};
  for (std::size_t i = 0; i < out.axes.size(); ++i) {
    std::vector<double> axis;
    if (distal[i].value("joint", "") != names[i])
      return Error{file, 0, "layout: distal axis " + std::to_string(i) + " is not " + names[i]};
    if (auto problem = readFloats(distal[i], "axis", 3, axis))
      return Error{file, 0, "layout: " + names[i] + " " + *problem};
    out.axes[i] = glm::dvec3(axis[0], axis[1], axis[2]);
    if (std::abs(glm::length(out.axes[i]) - 1.0) > 1e-6)
      return Error{file, 0, "layout: axis of " + names[i] + " is not a unit vector"};
  }

  out.model = createFingerModel(spec, 0);
  const std::vector<ParameterView> params = out.model->parameters();
  const Json& tensors = header.value("tensors", Json::array());
  if (!tensors.is_array() || tensors.size() != params.size())
    return Error{file, 0,
                 "expected " + std::to_string(params.size()) + " tensors for " +
                     architectureName(spec.architecture) + ", found " +
                     std::to_string(tensors.is_array() ? tensors.size() : 0)};
  const std::size_t dataBytes = bytes->size() - parsed->dataOffset;
  if (header.value("data_bytes", std::size_t(0)) != dataBytes)
    return Error{file, 0,
                 "truncated or padded model file: " + std::to_string(dataBytes) +
                     " data bytes, header says " +
                     std::to_string(header.value("data_bytes", std::size_t(0)))};
  const char* data = bytes->data() + parsed->dataOffset;
  if (header.value("data_fnv1a", "") != hex(fnv1a(data, dataBytes)))
    return Error{file, 0, "model data checksum mismatch (damaged file)"};
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Json& t = tensors[i];
    if (t.value("name", "") != params[i].name)
      return Error{file, 0, "tensor " + std::to_string(i) + ": expected '" + params[i].name + "'"};
    if (t.value("shape", Json()) != Json(params[i].shape))
      return Error{file, 0, "tensor '" + params[i].name + "' has the wrong shape"};
    const std::size_t offset = t.value("offset", std::size_t(0)),
                      count = t.value("count", std::size_t(0));
    if (count != params[i].count || offset > dataBytes ||
        count * sizeof(float) > dataBytes - offset)
      return Error{file, 0, "tensor '" + params[i].name + "' lies outside the data"};
    std::memcpy(params[i].data, data + offset, count * sizeof(float));
  }
  out.trainingJson = header.value("training", Json::object()).dump();
  return out;
}

// nlohmann's value() and get() throw on a field of another type ("format": 1); that is a
// refused file, not a crash.
Error wrongType(const std::filesystem::path& path, const Json::exception& error) {
  const std::string what = error.what();
  const auto close = what.find("] ");
  return Error{path.string(), 0,
               "model header has a field of the wrong type: " +
                   (close == std::string::npos ? what : what.substr(close + 2))};
}

} // namespace

Result<std::string> readModelHeader(const std::filesystem::path& path) {
  try {
    return readHeaderUnguarded(path);
  } catch (const Json::exception& error) {
    return wrongType(path, error);
  }
}

Result<FingerSynthesizer> loadModelFile(const std::filesystem::path& path) {
  try {
    return loadUnguarded(path);
  } catch (const Json::exception& error) {
    return wrongType(path, error);
  }
}

} // namespace twh
