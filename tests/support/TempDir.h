#pragma once

#include <filesystem>
#include <string>

namespace twh::test {

/// A fresh folder under the system's temporary directory, named after `name`, the process and
/// a counter (so unique per test, per process and across parallel test processes), removed
/// with everything in it on destruction.
class TempDir {
public:
  explicit TempDir(const std::string& name = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

} // namespace twh::test
