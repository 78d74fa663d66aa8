#include "core/models/CheckpointFile.h"

#include "core/io/AtomicFile.h"
#include "core/models/Checksum.h"

#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace twh {

namespace {

using Json = nlohmann::ordered_json;
constexpr char kMagic[8] = {'T', 'W', 'H', 'C', 'H', 'K', 'P', 'T'};
constexpr std::size_t kPreamble = 20;
constexpr const char* kFormat = "twh-training-checkpoint";

Result<CheckpointContents> failure(const std::filesystem::path& path, const std::string& what) {
  return Error{path.string(), 0, what};
}

} // namespace

std::optional<std::string_view> CheckpointContents::blob(const std::string& name) const {
  const auto found = blobs_.find(name);
  if (found == blobs_.end()) return std::nullopt;
  return std::string_view(data_).substr(found->second.first, found->second.second);
}

Result<Done> writeCheckpointFile(const std::filesystem::path& path, const std::string& stateJson,
                                 const std::vector<CheckpointBlob>& blobs) {
  Json header;
  header["format"] = kFormat;
  header["version"] = kCheckpointFileVersion;
  header["state"] = Json::parse(stateJson);
  Json table = Json::array();
  std::size_t offset = 0;
  std::uint64_t checksum = kFnv1aStart;
  for (const CheckpointBlob& b : blobs) {
    table.push_back({{"name", b.name}, {"offset", offset}, {"bytes", b.bytes.size()}});
    offset += b.bytes.size();
    checksum = fnv1a(b.bytes.data(), b.bytes.size(), checksum);
  }
  header["blobs"] = table;
  header["data_bytes"] = offset;
  header["data_fnv1a"] = checksumHex(checksum);
  const std::string text = header.dump();
  std::string preamble(kMagic, 8);
  const std::uint32_t version = kCheckpointFileVersion;
  const std::uint64_t length = text.size();
  preamble.append(reinterpret_cast<const char*>(&version), 4);
  preamble.append(reinterpret_cast<const char*>(&length), 8);
  auto file = AtomicFile::create(path);
  if (!file) return file.error();
  file->write(preamble);
  file->write(text);
  for (const CheckpointBlob& b : blobs)
    file->write(b.bytes);
  return file->commit();
}

Result<CheckpointContents> readCheckpointFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return failure(path, "cannot open checkpoint");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kPreamble || std::memcmp(bytes.data(), kMagic, 8) != 0)
    return failure(path, "not a TWH training checkpoint (bad magic)");
  std::uint32_t version;
  std::uint64_t headerLength;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&headerLength, bytes.data() + 12, 8);
  if (version != kCheckpointFileVersion)
    return failure(path, "checkpoint version " + std::to_string(version) + " is " +
                             (version > kCheckpointFileVersion ? "newer than" : "not") +
                             " what this build reads (" + std::to_string(kCheckpointFileVersion) +
                             ")");
  if (headerLength > bytes.size() - kPreamble)
    return failure(path, "truncated checkpoint (header)");
  const Json header =
      Json::parse(bytes.begin() + kPreamble,
                  bytes.begin() + std::ptrdiff_t(kPreamble + headerLength), nullptr, false);
  if (header.is_discarded() || !header.is_object())
    return failure(path, "checkpoint header is not valid JSON");
  const auto field = [&](const char* key, Json::value_t type) {
    const auto found = header.find(key);
    return found != header.end() && found->type() == type;
  };
  if (!field("format", Json::value_t::string) || header["format"] != kFormat)
    return failure(path, "not a TWH training checkpoint (format field)");
  if (!field("state", Json::value_t::object) || !field("blobs", Json::value_t::array) ||
      !field("data_bytes", Json::value_t::number_unsigned) ||
      !field("data_fnv1a", Json::value_t::string))
    return failure(path, "checkpoint header lacks state, blobs, data_bytes or data_fnv1a");
  const std::size_t dataOffset = kPreamble + std::size_t(headerLength);
  const std::size_t dataBytes = bytes.size() - dataOffset;
  if (header["data_bytes"].get<std::size_t>() != dataBytes)
    return failure(path, "truncated or padded checkpoint: " + std::to_string(dataBytes) +
                             " data bytes, header says " +
                             std::to_string(header["data_bytes"].get<std::size_t>()));
  if (header["data_fnv1a"].get<std::string>() !=
      checksumHex(fnv1a(bytes.data() + dataOffset, dataBytes)))
    return failure(path, "checkpoint data checksum mismatch (damaged file)");
  CheckpointContents out;
  std::size_t expected = 0;
  for (const Json& b : header["blobs"]) {
    if (!b.is_object() || !b.contains("name") || !b["name"].is_string() || !b.contains("offset") ||
        !b["offset"].is_number_unsigned() || !b.contains("bytes") ||
        !b["bytes"].is_number_unsigned())
      return failure(path, "checkpoint blob table entry without name, offset and bytes");
    const std::string name = b["name"];
    const auto offset = b["offset"].get<std::size_t>(), size = b["bytes"].get<std::size_t>();
    if (offset != expected || size > dataBytes - offset)
      return failure(path, "checkpoint blob '" + name + "' lies outside the data");
    if (!out.blobs_.emplace(name, std::pair{offset, size}).second)
      return failure(path, "checkpoint blob '" + name + "' appears twice");
    expected = offset + size;
  }
  if (expected != dataBytes) return failure(path, "checkpoint data has bytes no blob owns");
  out.stateJson = header["state"].dump();
  out.data_ = bytes.substr(dataOffset);
  return out;
}

} // namespace twh
