#include "app/cli/Commands.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace twh::cli {

int forwardToMl(const std::vector<std::string>& args) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path ml =
      (error ? std::filesystem::path(".") : self.parent_path()) / "twh-ml";
  // OpenMP reads this when libtorch loads: idle threads must not spin against OpenBLAS.
  setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
  std::vector<std::string> argv{"twh-ml"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> pointers;
  for (std::string& a : argv)
    pointers.push_back(a.data());
  pointers.push_back(nullptr);
  execv(ml.c_str(), pointers.data());
  std::cerr << "twh: cannot run " << ml.string() << " (the model tools): " << std::strerror(errno)
            << "\n";
  return 2;
}

namespace {

int forwardCommand(const char* name, const std::vector<std::string>& args) {
  std::vector<std::string> all{name};
  all.insert(all.end(), args.begin(), args.end());
  return forwardToMl(all);
}

} // namespace

int runTrainForward(const std::vector<std::string>& args) {
  return forwardCommand("train", args);
}
int runModelForward(const std::vector<std::string>& args) {
  return forwardCommand("model", args);
}
int runSynthForward(const std::vector<std::string>& args) {
  return forwardCommand("synth", args);
}
int runEvalForward(const std::vector<std::string>& args) {
  return forwardCommand("eval", args);
}

} // namespace twh::cli
