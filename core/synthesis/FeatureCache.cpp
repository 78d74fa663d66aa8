#include "core/synthesis/FeatureCache.h"

#include "core/io/AtomicFile.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace twh {

namespace {

constexpr char kMagic[4] = {'T', 'W', 'H', 'F'};

struct Hash {
  std::uint64_t value = 1469598103934665603ull; // FNV-1a 64
  void add(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i)
      value = (value ^ p[i]) * 1099511628211ull;
  }
  void add(const std::string& s) { add(s.data(), s.size() + 1); }
  template <class T> void addValue(const T& v) { add(&v, sizeof v); }
};

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

Result<Done> hashFile(Hash& key, const std::filesystem::path& path) {
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  if (error) return Error{path.string(), 0, "cannot stat: " + error.message()};
  const auto time = std::filesystem::last_write_time(path, error);
  if (error) return Error{path.string(), 0, "cannot stat: " + error.message()};
  key.addValue(std::uint64_t(size));
  key.addValue(std::int64_t(time.time_since_epoch().count()));
  return Done{};
}

struct Keys {
  std::uint64_t paths;
  std::uint64_t content;
};

Result<Keys> takeKeys(const std::filesystem::path& bvh,
                      const std::optional<std::filesystem::path>& wav) {
  Hash paths;
  paths.add(std::filesystem::absolute(bvh).lexically_normal().string());
  paths.add(wav ? std::filesystem::absolute(*wav).lexically_normal().string() : std::string());
  Hash content = paths;
  content.addValue(kPipelineVersion);
  content.addValue(kCacheFileVersion);
  if (auto r = hashFile(content, bvh); !r) return r.error();
  // The roles file loadJointRoles reads beside the take changes the layout.
  const std::filesystem::path roles = bvh.string() + ".roles.json";
  if (std::filesystem::exists(roles))
    if (auto r = hashFile(content, roles); !r) return r.error();
  if (wav)
    if (auto r = hashFile(content, *wav); !r) return r.error();
  return Keys{paths.value, content.value};
}

template <class T> void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

} // namespace

std::string encodeTakeFrames(const TakeFrames& frames, std::uint64_t key) {
  std::string out(kMagic, 4);
  put(out, kCacheFileVersion);
  put(out, key);
  put(out, std::uint64_t(frames.frames));
  put(out, std::uint32_t(frames.inputDim));
  put(out, std::uint32_t(frames.fingerJoints));
  put(out, std::uint32_t(frames.hasFingers));
  put(out, frames.layoutFingerprint);
  out.append(reinterpret_cast<const char*>(frames.inputs.data()),
             frames.inputs.size() * sizeof(float));
  out.append(reinterpret_cast<const char*>(frames.fingerQuats.data()),
             frames.fingerQuats.size() * sizeof(float));
  return out;
}

Result<TakeFrames> decodeTakeFrames(const std::string& bytes, std::uint64_t key,
                                    const std::string& file) {
  constexpr std::size_t kHeader = 4 + 4 + 8 + 8 + 4 + 4 + 4 + 8;
  if (bytes.size() < kHeader || std::memcmp(bytes.data(), kMagic, 4) != 0)
    return Error{file, 0, "not a feature cache file"};
  std::uint32_t version, inputDim, fingerJoints, hasFingers;
  std::uint64_t storedKey, frames, fingerprint;
  const char* p = bytes.data() + 4;
  std::memcpy(&version, p, 4), p += 4;
  std::memcpy(&storedKey, p, 8), p += 8;
  std::memcpy(&frames, p, 8), p += 8;
  std::memcpy(&inputDim, p, 4), p += 4;
  std::memcpy(&fingerJoints, p, 4), p += 4;
  std::memcpy(&hasFingers, p, 4), p += 4;
  std::memcpy(&fingerprint, p, 8), p += 8;
  if (version != kCacheFileVersion)
    return Error{file, 0, "feature cache from another pipeline version"};
  if (storedKey != key) return Error{file, 0, "feature cache key does not match the take"};
  if (inputDim > 1u << 16 || fingerJoints > 1u << 16)
    return Error{file, 0, "feature cache layout is out of range"};
  const std::size_t floats = frames * (inputDim + fingerJoints * 4);
  if (frames > (1ull << 32) || bytes.size() != kHeader + floats * sizeof(float))
    return Error{file, 0, "feature cache file is truncated or oversized"};
  TakeFrames out;
  out.frames = frames;
  out.hasFingers = hasFingers != 0;
  out.inputDim = inputDim;
  out.fingerJoints = fingerJoints;
  out.layoutFingerprint = fingerprint;
  out.inputs.resize(frames * inputDim);
  out.fingerQuats.resize(frames * fingerJoints * 4);
  std::memcpy(out.inputs.data(), p, out.inputs.size() * sizeof(float));
  std::memcpy(out.fingerQuats.data(), p + out.inputs.size() * sizeof(float),
              out.fingerQuats.size() * sizeof(float));
  return out;
}

Result<std::filesystem::path>
FeatureCache::entryPath(const std::filesystem::path& bvh,
                        const std::optional<std::filesystem::path>& wav) const {
  auto keys = takeKeys(bvh, wav);
  if (!keys) return keys.error();
  return folder_ / (hex(keys->paths) + "-" + hex(keys->content) + ".twhf");
}

Result<TakeFrames> FeatureCache::load(const std::filesystem::path& bvh,
                                      const std::optional<std::filesystem::path>& wav,
                                      bool* fromCache) const {
  auto keys = takeKeys(bvh, wav);
  if (!keys) return keys.error();
  const std::string prefix = hex(keys->paths) + "-";
  const std::filesystem::path entry = folder_ / (prefix + hex(keys->content) + ".twhf");
  if (fromCache) *fromCache = false;
  {
    std::ifstream in(entry, std::ios::binary);
    if (in) {
      std::ostringstream bytes;
      bytes << in.rdbuf();
      auto frames = decodeTakeFrames(bytes.str(), keys->content, entry.string());
      if (frames) {
        if (fromCache) *fromCache = true;
        return frames;
      }
    }
  }
  auto frames = loadTakeFrames(bvh, wav);
  if (!frames) return frames;
  std::error_code error;
  std::filesystem::create_directories(folder_, error);
  if (error)
    return Error{folder_.string(), 0, "cannot create the feature cache folder: " + error.message()};
  // Older entries of this take go; temporaries do not: another process (a rank of the same
  // training job) may be writing this very entry beside us.
  for (const auto& old : std::filesystem::directory_iterator(folder_, error)) {
    const std::filesystem::path& path = old.path();
    if (path.filename().string().starts_with(prefix) && path.extension() == ".twhf" &&
        path != entry)
      std::filesystem::remove(path, error);
  }
  auto file = AtomicFile::create(entry);
  if (!file) return file.error();
  file->write(encodeTakeFrames(*frames, keys->content));
  if (auto done = file->commit(); !done) return done.error();
  return frames;
}

} // namespace twh
