#include "core/motion/BvhReader.h"

#include "core/motion/BvhHierarchy.h"
#include "core/motion/BvhMotion.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace twh {

namespace {

constexpr std::uint64_t kMaxFileBytes = 16ull << 30;

} // namespace

Result<Skeleton> parseBvhHierarchy(std::string_view text, const std::string& fileName) {
  auto hierarchy = bvh::parseHierarchy(text, fileName, false);
  if (!hierarchy) return hierarchy.error();
  return std::move(hierarchy->skeleton);
}

Result<BvhFile> parseBvh(std::string_view text, const std::string& fileName,
                         const BvhReadOptions& options) {
  if (text.empty()) return Error{fileName, 0, "the file is empty"};
  auto hierarchy = bvh::parseHierarchy(text, fileName, true);
  if (!hierarchy) return hierarchy.error();
  return bvh::parseMotion(std::move(hierarchy->skeleton), hierarchy->rest,
                          text.data() + text.size(), hierarchy->line, fileName, options);
}

Result<Skeleton> readBvhSkeleton(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{name, 0, std::string("cannot open: ") + std::strerror(errno)};
  std::string head(kMaxHeaderBytes, '\0');
  in.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(in.gcount()));
  if (head.empty()) return Error{name, 0, "the file is empty"};
  auto hierarchy = bvh::parseHierarchy(head, name, true);
  if (!hierarchy) return hierarchy.error();
  return std::move(hierarchy->skeleton);
}

Result<BvhFile> readBvh(const std::filesystem::path& path, const BvhReadOptions& options) {
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{name, 0, std::string("cannot open: ") + std::strerror(errno)};
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    return Error{name, 0, "not a regular file"};
  }
  const std::uint64_t size = std::uint64_t(info.st_size);
  if (size == 0) {
    ::close(fd);
    return Error{name, 0, "the file is empty"};
  }
  if (size > kMaxFileBytes) {
    ::close(fd);
    return Error{name, 0,
                 "the file is " + std::to_string(size >> 20) + " MB; at most 16 GB are read"};
  }
  // MAP_POPULATE maps the whole file at once instead of one page fault per 4 KB.
  void* mapped = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (mapped == MAP_FAILED)
    return Error{name, 0, std::string("cannot map the file: ") + std::strerror(errno)};
  auto result = parseBvh({static_cast<const char*>(mapped), std::size_t(size)}, name, options);
  ::munmap(mapped, size);
  return result;
}

} // namespace twh
