#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <catch2/catch.hpp>

/// What one run of build/bin/twh printed and returned.
struct TwhRun {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs build/bin/twh with arguments (shell-quoted by the caller) and captures both streams.
inline TwhRun runTwh(const std::string& args) {
  static int counter = 0;
  const std::filesystem::path errFile = std::filesystem::temp_directory_path() /
                                        ("twh-cli-err-" + std::to_string(::getpid()) + "-" + std::to_string(++counter));
  const std::string command = std::string(TWH_BIN_DIR) + "/twh " + args + " 2>" + errFile.string();
  TwhRun run;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  std::array<char, 65536> buffer{};
  while (std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe)) run.out.append(buffer.data(), got);
  const int raw = ::pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream err(errFile);
  run.err.assign(std::istreambuf_iterator<char>(err), {});
  std::filesystem::remove(errFile);
  return run;
}
