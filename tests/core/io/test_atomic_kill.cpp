// kill -9 in the middle of a save: the previous file must survive whole, and at most one
// stray temporary file (`<name>.tmp-*`) may remain, since a killed process cleans nothing.
#include "core/annotations/AnnotationJson.h"
#include "core/io/AtomicFile.h"
#include "tests/support/TempDir.h"
#include "tests/support/TextFiles.h"

#include <catch2/catch.hpp>
#include <csignal>
#include <fstream>
#include <random>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace twh;
namespace fs = std::filesystem;

namespace {

// Names in `dir` other than `kept`; each must be a temporary file of `kept`.
std::vector<std::string> strayFiles(const fs::path& dir, const std::string& kept) {
  std::vector<std::string> stray;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != kept) stray.push_back(entry.path().filename().string());
  return stray;
}

void killAndReap(pid_t child) {
  REQUIRE(::kill(child, SIGKILL) == 0);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
}

} // namespace

TEST_CASE("kill -9 after 8 MB of an AtomicFile save leaves the old file and one temp file") {
  test::TempDir dir;
  const fs::path file = dir.path() / "export.csv";
  std::ofstream(file, std::ios::binary) << "old content\n";
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    auto out = AtomicFile::create(file);
    if (!out) ::_exit(3);
    const std::string block(1 << 20, 'x');
    for (int i = 0; i < 8; ++i)
      out->write(block);
    std::fflush(out->stream());
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(4);
    for (;;) {
      out->write(block);
      std::fflush(out->stream());
      ::usleep(1000);
    }
  }
  ::close(ready[1]);
  char byte = 0;
  REQUIRE(::read(ready[0], &byte, 1) == 1);
  ::close(ready[0]);
  killAndReap(child);

  CHECK(test::readText(file) == "old content\n");
  const auto stray = strayFiles(dir.path(), "export.csv");
  REQUIRE(stray.size() == 1);
  CHECK_THAT(stray[0], Catch::StartsWith("export.csv.tmp-"));
  CHECK(fs::file_size(dir.path() / stray[0]) >= (8u << 20));
}

TEST_CASE("kill -9 during a sidecar save leaves the last complete sidecar, never a torn one") {
  test::TempDir dir;
  const fs::path file = dir.path() / "take.annotations.json";
  AnnotationDocument before;
  REQUIRE(before.addTier(Tier{"t", "", std::nullopt, {{0, 10, "a", ""}}}));
  REQUIRE(writeAnnotationsJson(file, before));
  AnnotationDocument after;
  Tier many{"many", "", std::nullopt, {}};
  for (std::int64_t i = 0; i < 30000; ++i)
    many.intervals.push_back({i * 10, i * 10 + 5, "label", "note"});
  REQUIRE(after.addTier(std::move(many)));

  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0)
    for (;;)
      if (!writeAnnotationsJson(file, after)) ::_exit(3);
  // Kill once a temporary file of the second or a later save has data in it: by then at
  // least one save has completed and the next is part way through.
  bool seenRename = false;
  for (int polls = 0; polls < 200000; ++polls) {
    std::error_code ec;
    if (!seenRename && fs::file_size(file, ec) > 1000 && !ec) seenRename = true;
    bool writing = false;
    for (const auto& name : strayFiles(dir.path(), file.filename().string())) {
      std::error_code ec;
      if (fs::file_size(dir.path() / name, ec) > 0 && !ec) writing = true;
    }
    if (seenRename && writing) break;
    ::usleep(100);
  }
  killAndReap(child);

  REQUIRE(seenRename);
  auto read = readAnnotationsJson(file);
  REQUIRE(read);
  CHECK(*read == after);
  CHECK(strayFiles(dir.path(), file.filename().string()).size() <= 1);
}
