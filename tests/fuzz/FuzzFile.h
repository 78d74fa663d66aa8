#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <sys/mman.h>
#include <unistd.h>

namespace twh::fuzz {

/// An in-memory file (memfd) that readers taking a path open as /proc/self/fd/N, so a
/// harness can feed bytes to them without touching the disk. Rewritten for every input.
class MemoryFile {
public:
  MemoryFile() : fd_(::memfd_create("twh-fuzz", 0)) {}
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  /// Replaces the contents with `size` bytes; returns the path that opens them.
  std::filesystem::path write(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) __builtin_trap();
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, off_t(done));
      if (n <= 0) __builtin_trap();
      done += std::size_t(n);
    }
    return "/proc/self/fd/" + std::to_string(fd_);
  }

private:
  int fd_;
};

} // namespace twh::fuzz
