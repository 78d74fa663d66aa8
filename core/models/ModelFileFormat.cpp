#include "core/models/ModelFileFormat.h"

#include "core/models/Checksum.h"
#include "core/synthesis/FeatureCache.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

namespace twh {

namespace {

using Json = nlohmann::ordered_json;
constexpr char kMagic[8] = {'T', 'W', 'H', 'M', 'O', 'D', 'E', 'L'};
constexpr std::size_t kPreamble = 20;

Json sizesJson(const ModelSizes& s) {
  return {
      {"hidden", s.hidden}, {"recurrent", s.recurrent}, {"latent", s.latent}, {"layers", s.layers}};
}

Json layoutJson(const SynthesisLayout& from, const DistalAxes& axes) {
  Json layout;
  layout["fps"] = kModelFps;
  layout["pipeline_version"] = kPipelineVersion;
  layout["input_dim"] = from.inputDim();
  layout["output_dim"] = from.outputDim();
  layout["upper_body_joints"] = from.upperBodyNames;
  layout["finger_joints"] = from.fingerNames;
  layout["inputs"] = from.inputNames();
  layout["outputs"] = from.outputNames();
  Json distal = Json::array();
  const auto names = from.distalNames();
  for (std::size_t i = 0; i < axes.size(); ++i)
    distal.push_back({{"joint", names[i]}, {"axis", {axes[i].x, axes[i].y, axes[i].z}}});
  layout["distal_axes"] = distal;
  return layout;
}

/// A whole number >= 0 at `key` of the object `j`; nullopt when it is missing or of another
/// kind (a float such as 1e300 would overflow the cast). Throws like value() on a non-object.
std::optional<std::uint64_t> wholeNumber(const Json& j, const char* key) {
  const Json v = j.value(key, Json());
  if (!v.is_number_unsigned()) return std::nullopt;
  return v.get<std::uint64_t>();
}

template <class T>
std::optional<std::string> readFloats(const Json& j, const char* key, std::size_t size,
                                      std::vector<T>& out) {
  if (!j.contains(key) || !j[key].is_array() || j[key].size() != size)
    return std::string(key) + ": expected " + std::to_string(size) + " numbers";
  out.clear();
  for (const Json& v : j[key]) {
    // In T's range: 1e300 is a finite double but no float.
    const double d = v.is_number() ? v.get<double>() : NAN;
    if (!(std::abs(d) <= double(std::numeric_limits<T>::max())))
      return std::string(key) + ": not a finite number";
    out.push_back(static_cast<T>(d));
  }
  return std::nullopt;
}

Json skeletonJson(const SynthesisSkeleton& model) {
  const Skeleton& skeleton = model.skeleton;
  Json joints = Json::array();
  for (std::size_t j = 0; j < skeleton.jointCount(); ++j) {
    const JointRoleInfo& info = model.layout.roles.joints[j];
    const glm::dvec3& o = skeleton.offsets[j];
    joints.push_back({{"name", skeleton.names[j]},
                      {"parent", skeleton.parents[j]},
                      {"offset", {o.x, o.y, o.z}},
                      {"role", roleName(info.role)},
                      {"side", sideName(info.side)},
                      {"finger", fingerName(info.finger)},
                      {"segment", info.segment}});
  }
  Json endSites = Json::array();
  for (const EndSite& e : skeleton.endSites)
    endSites.push_back({{"parent", e.parent}, {"offset", {e.offset.x, e.offset.y, e.offset.z}}});
  return {{"joints", joints}, {"end_sites", endSites}};
}

/// A joint index at `key` of `j` in [lowest, below); nullopt otherwise.
std::optional<int> jointIndex(const Json& j, const char* key, int lowest, std::size_t below) {
  const Json v = j.value(key, Json());
  if (!v.is_number_integer()) return std::nullopt;
  const auto index = v.get<std::int64_t>();
  if (index < lowest || index >= std::int64_t(below)) return std::nullopt;
  return int(index);
}

std::optional<std::string> readOffset(const Json& j, glm::dvec3& out) {
  std::vector<double> offset;
  if (auto problem = readFloats(j, "offset", 3, offset)) return problem;
  out = glm::dvec3(offset[0], offset[1], offset[2]);
  return std::nullopt;
}

/// The training skeleton; the TWH skeleton when the header has none.
std::optional<std::string> readSkeleton(const Json& header, SynthesisSkeleton& out) {
  if (!header.contains("skeleton")) {
    out = twhSynthesisSkeleton();
    return std::nullopt;
  }
  const Json& json = header["skeleton"];
  const Json& joints = json.value("joints", Json());
  const Json& endSites = json.value("end_sites", Json());
  if (!joints.is_array() || joints.empty() || !endSites.is_array())
    return "skeleton: expected joints and end_sites";
  Skeleton skeleton;
  SkeletonRoles roles;
  std::set<std::string> names;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Json& joint = joints[j];
    const std::string what = "skeleton joint " + std::to_string(j);
    const std::string name = joint.value("name", "");
    if (name.empty() || !names.insert(name).second) return what + ": a name of its own is needed";
    const auto parent = jointIndex(joint, "parent", -1, j);
    if (!parent) return what + ": parent must be -1 or an earlier joint";
    glm::dvec3 offset;
    if (auto problem = readOffset(joint, offset)) return what + ": " + *problem;
    const auto role = parseRole(joint.value("role", ""));
    const auto side = parseSide(joint.value("side", ""));
    const std::string fingerText = joint.value("finger", "");
    const auto finger = fingerText.empty() ? FingerName::None : parseFinger(fingerText);
    const auto segment = wholeNumber(joint, "segment");
    if (!role || !side || !finger || !segment || *segment > 4)
      return what + ": unknown role, side, finger or segment";
    skeleton.names.push_back(name);
    skeleton.parents.push_back(*parent);
    skeleton.offsets.push_back(offset);
    skeleton.channels.emplace_back();
    roles.joints.push_back({*role, *side, *finger, std::uint8_t(*segment), RoleSource::File});
  }
  for (std::size_t e = 0; e < endSites.size(); ++e) {
    EndSite site;
    const auto parent = jointIndex(endSites[e], "parent", 0, joints.size());
    if (!parent) return "skeleton end site " + std::to_string(e) + ": parent is not a joint";
    site.parent = *parent;
    if (auto problem = readOffset(endSites[e], site.offset))
      return "skeleton end site " + std::to_string(e) + ": " + *problem;
    skeleton.endSites.push_back(site);
  }
  roles.index(skeleton);
  auto layout = makeSynthesisLayout(skeleton, std::move(roles), "");
  if (!layout) return "skeleton: " + layout.error().message;
  out = {std::move(skeleton), std::move(*layout)};
  return std::nullopt;
}

/// Architecture, preset, skeleton, sizes and the layout names; fills the spec and the
/// skeleton on success.
std::optional<std::string> checkSpec(const Json& header, ModelSpec& spec,
                                     SynthesisSkeleton& skeleton) {
  if (header.value("format", "") != "twh-finger-model")
    return "not a TWH finger model (format field)";
  const auto arch = parseArchitecture(header.value("architecture", ""));
  if (!arch) return "unknown architecture '" + header.value("architecture", "") + "'";
  const auto preset = parsePreset(header.value("preset", ""));
  if (!preset) return "unknown preset '" + header.value("preset", "") + "'";
  if (auto problem = readSkeleton(header, skeleton)) return problem;
  const SynthesisLayout& from = skeleton.layout;
  spec = makeModelSpec(*arch, *preset, from.inputDim(), from.outputDim());
  if (header.value("sizes", Json()) != sizesJson(spec.sizes))
    return "sizes do not match the " + std::string(presetName(*preset)) + " preset of " +
           architectureName(*arch);
  const Json& layout = header.value("layout", Json::object());
  const auto pipeline = wholeNumber(layout, "pipeline_version");
  if (!pipeline) return "layout: pipeline_version is not a whole number";
  if (*pipeline != kPipelineVersion)
    return "made by pipeline version " + std::to_string(*pipeline) + ", this build has " +
           std::to_string(kPipelineVersion);
  if (layout.value("inputs", Json()) != Json(from.inputNames()))
    return "input layout differs from the skeleton's";
  if (layout.value("outputs", Json()) != Json(from.outputNames()))
    return "output layout differs from the skeleton's";
  if (layout.value("finger_joints", Json()) != Json(from.fingerNames))
    return "finger joints differ from the skeleton's";
  return std::nullopt;
}

std::optional<std::string> readNormalisation(const Json& header, ModelFileContents& out) {
  const Json& norm = header.value("normalisation", Json::object());
  const std::size_t inputDim = out.skeleton.layout.inputDim();
  const std::size_t outputDim = out.skeleton.layout.outputDim();
  for (auto [key, size, target] : {std::tuple{"input_mean", inputDim, &out.inputs.mean},
                                   std::tuple{"input_std", inputDim, &out.inputs.std},
                                   std::tuple{"output_mean", outputDim, &out.outputs.mean},
                                   std::tuple{"output_std", outputDim, &out.outputs.std}})
    if (auto problem = readFloats(norm, key, size, *target)) return "normalisation " + *problem;
  for (const auto* stds : {&out.inputs.std, &out.outputs.std})
    for (float s : *stds)
      if (!(s > 0.0f)) return "normalisation: a standard deviation is not positive";
  return std::nullopt;
}

std::optional<std::string> readAxes(const Json& header, const SynthesisLayout& from,
                                    DistalAxes& axes) {
  const Json& distal = header.value("layout", Json::object()).value("distal_axes", Json::array());
  const auto names = from.distalNames();
  axes.assign(names.size(), glm::dvec3(0.0));
  if (!distal.is_array() || distal.size() != axes.size())
    return "layout: expected " + std::to_string(axes.size()) + " distal axes";
  for (std::size_t i = 0; i < axes.size(); ++i) {
    std::vector<double> axis;
    if (distal[i].value("joint", "") != names[i])
      return "layout: distal axis " + std::to_string(i) + " is not " + names[i];
    if (auto problem = readFloats(distal[i], "axis", 3, axis))
      return "layout: " + names[i] + " " + *problem;
    axes[i] = glm::dvec3(axis[0], axis[1], axis[2]);
    if (std::abs(glm::length(axes[i]) - 1.0) > 1e-6)
      return "layout: axis of " + names[i] + " is not a unit vector";
  }
  return std::nullopt;
}

/// The tensor table: unique names, positive shapes, counts equal to the shapes, each
/// tensor right after the previous one and all of them filling `dataBytes` exactly.
std::optional<std::string> readTensors(const Json& header, std::size_t dataBytes,
                                       std::vector<ModelTensor>& out) {
  const Json& tensors = header.value("tensors", Json::array());
  if (!tensors.is_array()) return "tensors: expected an array";
  std::set<std::string> names;
  std::size_t next = 0;
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    const Json& t = tensors[i];
    ModelTensor tensor;
    tensor.name = t.value("name", "");
    if (tensor.name.empty()) return std::string("tensor ") + std::to_string(i) + ": no name";
    if (!names.insert(tensor.name).second) return "tensor '" + tensor.name + "' appears twice";
    const std::string what = "tensor '" + tensor.name + "'";
    const Json& shape = t.value("shape", Json());
    if (!shape.is_array()) return what + ": shape is not a list";
    std::size_t product = 1;
    for (const Json& d : shape) {
      const std::uint64_t size = d.is_number_unsigned() ? d.get<std::uint64_t>() : 0;
      if (size == 0 || size > std::uint64_t(INT64_MAX))
        return what + ": shape must be positive whole numbers";
      if (size > dataBytes / sizeof(float) / product) return what + " lies outside the data";
      product *= std::size_t(size);
      tensor.shape.push_back(std::int64_t(size));
    }
    const auto offset = wholeNumber(t, "offset"), count = wholeNumber(t, "count");
    if (!offset || !count) return what + ": offset and count must be whole numbers";
    if (*count != product)
      return what + ": count " + std::to_string(*count) + " differs from its shape (" +
             std::to_string(product) + ")";
    if (*offset != next)
      return what + " starts at byte " + std::to_string(*offset) + ", expected " +
             std::to_string(next) + " (right after the previous tensor)";
    tensor.offset = next;
    tensor.count = product;
    next += product * sizeof(float);
    out.push_back(std::move(tensor));
  }
  if (next != dataBytes)
    return "the tensors fill " + std::to_string(next) + " of the " + std::to_string(dataBytes) +
           " data bytes";
  return std::nullopt;
}

Result<ModelFileContents> decodeUnguarded(std::string bytes, const std::string& file) {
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
  if (version == 0)
    return Error{file, 0,
                 "model file version 0 is not supported (expected 1 to " +
                     std::to_string(kModelFileVersion) + ")"};
  if (headerLength > bytes.size() - kPreamble)
    return Error{file, 0, "truncated model file (header)"};
  const Json header =
      Json::parse(bytes.begin() + kPreamble,
                  bytes.begin() + std::ptrdiff_t(kPreamble + headerLength), nullptr, false);
  if (header.is_discarded() || !header.is_object())
    return Error{file, 0, "model header is not valid JSON"};

  ModelFileContents out;
  if (auto problem = checkSpec(header, out.spec, out.skeleton)) return Error{file, 0, *problem};
  if (auto problem = readNormalisation(header, out)) return Error{file, 0, *problem};
  if (auto problem = readAxes(header, out.skeleton.layout, out.axes))
    return Error{file, 0, *problem};
  const Json& training = header.value("training", Json::object());
  if (!training.is_object()) return Error{file, 0, "training: expected an object"};
  out.trainingJson = training.dump();

  const std::size_t dataBytes = bytes.size() - kPreamble - std::size_t(headerLength);
  const auto claimed = wholeNumber(header, "data_bytes");
  if (!claimed) return Error{file, 0, "data_bytes is not a whole number"};
  if (*claimed != dataBytes)
    return Error{file, 0,
                 "truncated or padded model file: " + std::to_string(dataBytes) +
                     " data bytes, header says " + std::to_string(*claimed)};
  if (auto problem = readTensors(header, dataBytes, out.tensors)) return Error{file, 0, *problem};
  std::size_t parameters = 0;
  for (const ModelTensor& t : out.tensors)
    parameters += t.count;
  const auto claimedParameters = wholeNumber(header, "parameters");
  if (!claimedParameters) return Error{file, 0, "parameters is not a whole number"};
  if (*claimedParameters != parameters)
    return Error{file, 0,
                 "parameters: the tensors hold " + std::to_string(parameters) +
                     ", the header says " + std::to_string(*claimedParameters)};
  bytes.erase(0, kPreamble + std::size_t(headerLength));
  if (header.value("data_fnv1a", "") != checksumHex(fnv1a(bytes.data(), bytes.size())))
    return Error{file, 0, "model data checksum mismatch (damaged file)"};
  out.data = std::move(bytes);
  return out;
}

} // namespace

std::string encodeModelFile(const ModelFileContents& contents) {
  const ModelSpec& spec = contents.spec;
  Json header;
  // A model of the TWH skeleton stays a version 1 file, which older builds read too.
  const bool twh = sameSkeleton(contents.skeleton, twhSynthesisSkeleton());
  const std::uint32_t version = twh ? 1 : kModelFileVersion;
  header["format"] = "twh-finger-model";
  header["version"] = version;
  header["architecture"] = architectureName(spec.architecture);
  header["preset"] = presetName(spec.preset);
  header["sizes"] = sizesJson(spec.sizes);
  std::size_t parameters = 0;
  for (const ModelTensor& t : contents.tensors)
    parameters += t.count;
  header["parameters"] = parameters;
  header["layout"] = layoutJson(contents.skeleton.layout, contents.axes);
  if (!twh) header["skeleton"] = skeletonJson(contents.skeleton);
  header["normalisation"] = {{"input_mean", contents.inputs.mean},
                             {"input_std", contents.inputs.std},
                             {"output_mean", contents.outputs.mean},
                             {"output_std", contents.outputs.std}};
  Json training = Json::parse(contents.trainingJson, nullptr, false);
  header["training"] = training.is_object() ? training : Json::object();
  Json tensors = Json::array();
  for (const ModelTensor& t : contents.tensors)
    tensors.push_back(
        {{"name", t.name}, {"shape", t.shape}, {"offset", t.offset}, {"count", t.count}});
  header["tensors"] = tensors;
  header["data_bytes"] = contents.data.size();
  header["data_fnv1a"] = checksumHex(fnv1a(contents.data.data(), contents.data.size()));
  const std::string text = header.dump();
  std::string bytes(kMagic, 8);
  const std::uint64_t length = text.size();
  bytes.append(reinterpret_cast<const char*>(&version), 4);
  bytes.append(reinterpret_cast<const char*>(&length), 8);
  bytes += text;
  bytes += contents.data;
  return bytes;
}

// nlohmann's value() and get() throw on a field of another type ("format": 1); that is a
// refused file, not a crash.
Result<ModelFileContents> decodeModelFile(std::string bytes, const std::string& file) {
  try {
    return decodeUnguarded(std::move(bytes), file);
  } catch (const Json::exception& error) {
    const std::string what = error.what();
    const auto close = what.find("] ");
    return Error{file, 0,
                 "model header has a field of the wrong type: " +
                     (close == std::string::npos ? what : what.substr(close + 2))};
  }
}

Result<ModelFileContents> readModelFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string(), 0, "cannot open model file"};
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decodeModelFile(std::move(bytes), path.string());
}

} // namespace twh
