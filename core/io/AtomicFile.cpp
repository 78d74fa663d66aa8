#include "core/io/AtomicFile.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>
#include <utility>

namespace twh {

Result<AtomicFile> AtomicFile::create(const std::filesystem::path& path) {
  std::random_device entropy;
  const auto suffix = std::to_string(entropy()) + std::to_string(::getpid());
  std::filesystem::path temporary = path;
  temporary += ".tmp-" + suffix;
  std::FILE* file = std::fopen(temporary.c_str(), "wbx");
  if (!file)
    return Error{path.string(), 0, std::string("cannot write: ") + std::strerror(errno)};
  return AtomicFile(path, std::move(temporary), file);
}

AtomicFile::AtomicFile(std::filesystem::path target, std::filesystem::path temporary, std::FILE* file)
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
  const bool flushed = !failed_ && !std::ferror(file) && std::fflush(file) == 0 && ::fsync(fileno(file)) == 0;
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

} // namespace twh
