#include "core/io/AtomicFile.h"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstring>
#include <optional>
#include <random>
#include <signal.h>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace twh {

Result<AtomicFile> AtomicFile::create(const std::filesystem::path& path) {
  std::random_device entropy;
  std::string suffix = ".tmp-";
  suffix += std::to_string(::getpid());
  suffix += '-';
  suffix += std::to_string(entropy());
  std::filesystem::path temporary = path;
  temporary += suffix;
  std::FILE* file = std::fopen(temporary.c_str(), "wbx");
  if (!file) return Error{path.string(), 0, std::string("cannot write: ") + std::strerror(errno)};
  return AtomicFile(path, std::move(temporary), file);
}

AtomicFile::AtomicFile(std::filesystem::path target, std::filesystem::path temporary,
                       std::FILE* file)
    : target_(std::move(target)), temporary_(std::move(temporary)), file_(file) {}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : target_(std::move(other.target_)), temporary_(std::move(other.temporary_)),
      file_(std::exchange(other.file_, nullptr)), failed_(other.failed_) {}

AtomicFile::~AtomicFile() {
  if (!file_) return;
  std::fclose(file_);
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::write(std::string_view bytes) {
  if (!failed_ && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) failed_ = true;
}

Result<Done> AtomicFile::commit() {
  std::FILE* file = std::exchange(file_, nullptr);
  const bool flushed =
      !failed_ && !std::ferror(file) && std::fflush(file) == 0 && ::fsync(fileno(file)) == 0;
  const int savedErrno = errno;
  const bool closed = std::fclose(file) == 0;
  std::error_code ec;
  if (!flushed || !closed) {
    std::filesystem::remove(temporary_, ec);
    return Error{target_.string(), 0, std::string("write failed: ") + std::strerror(savedErrno)};
  }
  std::filesystem::rename(temporary_, target_, ec);
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
    return Error{target_.string(), 0, "cannot replace the file: " + ec.message()};
  }
  return Done{};
}

namespace {

/// The pid in a name ending in `.tmp-<pid>-<digits>` (AtomicFile::create's pattern).
std::optional<pid_t> temporaryOwner(const std::string& name) {
  const auto at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return std::nullopt;
  const char* first = name.data() + at + 5;
  const char* last = name.data() + name.size();
  pid_t pid = 0;
  const auto [dash, error] = std::from_chars(first, last, pid);
  if (error != std::errc() || dash == first || pid <= 0 || dash == last || *dash != '-')
    return std::nullopt;
  const char* random = dash + 1;
  if (random == last) return std::nullopt;
  for (const char* c = random; c != last; ++c)
    if (*c < '0' || *c > '9') return std::nullopt;
  return pid;
}

bool processRuns(pid_t pid) {
  return ::kill(pid, 0) == 0 || errno == EPERM;
}

} // namespace

std::vector<std::filesystem::path> removeStaleTemporaries(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  std::vector<fs::path> removed;
  std::error_code ec;
  const auto cutoff = fs::file_time_type::clock::now() - kStaleTemporaryAge;
  for (fs::directory_iterator it(directory, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code statError;
    if (!it->is_regular_file(statError) || it->is_symlink(statError)) continue;
    const auto owner = temporaryOwner(it->path().filename().string());
    if (!owner || processRuns(*owner)) continue;
    const auto written = fs::last_write_time(it->path(), statError);
    if (statError || written > cutoff) continue;
    if (fs::remove(it->path(), statError)) removed.push_back(it->path());
  }
  return removed;
}

} // namespace twh
