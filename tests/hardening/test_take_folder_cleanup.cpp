// Opening a take's annotation sidecar in the studio removes what saves killed with SIGKILL
// left in the take folder (removeStaleTemporaries), and leaves a running writer's file alone.
#include "app/studio/annotations/AnnotationSession.h"

#include <QCoreApplication>
#include <catch2/catch.hpp>
#include <fstream>
#include <random>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

QCoreApplication& coreApp() {
  static int argc = 1;
  static char name[] = "test_take_folder_cleanup";
  static char* argv[] = {name, nullptr};
  static auto* app = new QCoreApplication(argc, argv);
  return *app;
}

// A pid that no process has any more: a child that exited and was reaped.
pid_t deadPid() {
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) ::_exit(0);
  REQUIRE(::waitpid(child, nullptr, 0) == child);
  return child;
}

fs::path oldFile(const fs::path& file) {
  std::ofstream(file) << "{\"partial";
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::minutes(5));
  return file;
}

} // namespace

TEST_CASE("opening a sidecar removes the stale save temporaries of its take folder") {
  coreApp();
  const fs::path dir = fs::temp_directory_path() / ("twh-cleanup-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(std::random_device{}()));
  fs::create_directories(dir);
  const fs::path sidecar = dir / "take1.annotations.json";
  const std::string dead = std::to_string(deadPid());
  const fs::path stale = oldFile(dir / ("take1.annotations.json.tmp-" + dead + "-123"));
  const fs::path staleCsv = oldFile(dir / ("take1.features.csv.tmp-" + dead + "-9"));
  const fs::path live =
      oldFile(dir / ("take1.annotations.json.tmp-" + std::to_string(::getpid()) + "-4"));
  {
    twh::studio::AnnotationSession session;
    CHECK(session.open(sidecar).isEmpty());
    CHECK_FALSE(fs::exists(stale));
    CHECK_FALSE(fs::exists(staleCsv));
    CHECK(fs::exists(live));
  }
  fs::remove_all(dir);
}
