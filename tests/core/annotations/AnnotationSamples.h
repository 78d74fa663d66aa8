#pragma once

#include "core/annotations/Annotations.h"

#include <filesystem>
#include <functional>
#include <string>

namespace twh::test {

/// A document using every feature: three template tiers (with a participant, labels from
/// the vocabularies, notes with commas, quotes and line breaks), a free tier with non-ASCII
/// and unlabelled intervals, and an empty tier.
AnnotationDocument richDocument();

/// A fresh folder under the temp dir, removed with its contents on destruction.
class ScratchDir {
public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

/// Runs `read` on every file with `extension` in tests/data/malformed/<folder>/ and checks
/// that it fails with exactly "<file><text of the .expected file>". Returns how many ran.
int checkMalformedCorpus(const std::string& folder, const std::string& extension,
                         const std::function<std::string(const std::filesystem::path&)>& read);

std::string readFile(const std::filesystem::path& file);

} // namespace twh::test
