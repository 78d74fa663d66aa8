#pragma once

#include "tests/support/TempDir.h"

#include <array>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

/// What one run of build/bin/twh printed and returned.
struct TwhRun {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs build/bin/twh with arguments (shell-quoted by the caller) and captures both streams.
inline TwhRun runTwh(const std::string& args) {
  static int counter = 0;
  const std::filesystem::path errFile =
      std::filesystem::temp_directory_path() /
      ("twh-cli-err-" + std::to_string(::getpid()) + "-" + std::to_string(++counter));
  const std::string command = std::string(TWH_BIN_DIR) + "/twh " + args + " 2>" + errFile.string();
  TwhRun run;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 65536> buffer{};
  while (std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe))
    run.out.append(buffer.data(), got);
  const int raw = ::pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream err(errFile);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(errFile);
  return run;
}

/// A temporary folder (named after `name`) holding what `twh demo FOLDER/<into> <options>`
/// wrote; a test process makes it once (a function-static) and it is removed at exit.
struct DemoTakesFolder : twh::test::TempDir {
  DemoTakesFolder(const std::string& name, const std::string& options, const std::string& into = "")
      : TempDir(name) {
    const auto takes = into.empty() ? path() : path() / into;
    REQUIRE(runTwh("demo " + takes.string() + " " + options).status == 0);
  }
};
