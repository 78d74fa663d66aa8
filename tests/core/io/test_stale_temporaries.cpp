// Temporaries left by a save killed with SIGKILL are removed later by removeStaleTemporaries,
// and nothing else is: not a live writer's file, not a fresh one, not other names.
#include "core/io/AtomicFile.h"
#include "tests/support/TempDir.h"

#include <catch2/catch.hpp>
#include <csignal>
#include <fstream>
#include <random>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using namespace twh;
namespace fs = std::filesystem;

namespace {

void makeOld(const fs::path& file) {
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::minutes(2));
}

fs::path touch(const fs::path& file) {
  std::ofstream(file) << "x";
  return file;
}

// A child that starts an AtomicFile save of `target` and waits to be killed; returns its pid
// once the temporary exists.
pid_t startSave(const fs::path& target) {
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    auto out = AtomicFile::create(target);
    if (!out) ::_exit(3);
    out->write("partial");
    std::fflush(out->stream());
    const char byte = 1;
    if (::write(ready[1], &byte, 1) != 1) ::_exit(4);
    for (;;)
      ::pause();
  }
  ::close(ready[1]);
  char byte = 0;
  REQUIRE(::read(ready[0], &byte, 1) == 1);
  ::close(ready[0]);
  return child;
}

} // namespace

TEST_CASE("a killed save's temporary goes once its writer is dead and it is a minute old") {
  test::TempDir dir;
  const fs::path sidecar = touch(dir.path() / "take.annotations.json");
  const pid_t child = startSave(sidecar);
  fs::path temporary;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    if (entry.path() != sidecar) temporary = entry.path();
  REQUIRE(temporary.filename().string().starts_with("take.annotations.json.tmp-" +
                                                    std::to_string(child) + "-"));
  makeOld(temporary);
  CHECK(removeStaleTemporaries(dir.path()).empty()); // its writer still runs

  REQUIRE(::kill(child, SIGKILL) == 0);
  REQUIRE(::waitpid(child, nullptr, 0) == child);
  const std::string dead = std::to_string(child);
  const fs::path fresh = touch(dir.path() / ("fresh.csv.tmp-" + dead + "-42"));
  std::vector<fs::path> others = {
      touch(dir.path() / "notes.tmp-backup"),
      touch(dir.path() / ("no-random.tmp-" + dead + "-")),
      touch(dir.path() / ("letters.tmp-" + dead + "-12ab")),
      touch(dir.path() / ".tmp-1-2"),
      touch(dir.path() / ("mine.tmp-" + std::to_string(::getpid()) + "-7")),
      sidecar};
  fs::create_directory(dir.path() / ("folder.tmp-" + dead + "-5"));
  others.push_back(dir.path() / ("folder.tmp-" + dead + "-5"));
  fs::create_symlink(sidecar, dir.path() / ("link.tmp-" + dead + "-9"));
  others.push_back(dir.path() / ("link.tmp-" + dead + "-9"));
  for (const fs::path& p : others)
    makeOld(p);

  CHECK(removeStaleTemporaries(dir.path()) == std::vector<fs::path>{temporary});
  CHECK_FALSE(fs::exists(temporary));
  CHECK(fs::exists(fresh));
  for (const fs::path& p : others) {
    INFO(p.filename().string());
    CHECK(fs::exists(fs::symlink_status(p)));
  }
  CHECK(removeStaleTemporaries(dir.path() / "missing").empty());
}
