#include "render/HeadlessDisplay.h"

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

namespace twh::render {
namespace {

constexpr int kFirstDisplay = 90;
constexpr int kDisplaysToTry = 100;
constexpr auto kStartTimeout = std::chrono::seconds(10);

/// ":n" (built by appending: GCC 12 warns falsely on ":" + std::to_string(n)).
std::string displayName(int n) {
  std::string name = ":";
  name += std::to_string(n);
  return name;
}

std::string findXvfb() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate =
        std::filesystem::path(dirs.substr(start, end - start)) / "Xvfb";
    if (!candidate.parent_path().empty() && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = end + 1;
  }
  return {};
}

/// The pid written in display n's lock file by the server holding it, or -1.
int lockOwner(int n) {
  std::ifstream lock("/tmp/.X" + std::to_string(n) + "-lock");
  int pid = -1;
  lock >> pid;
  return lock ? pid : -1;
}

/// Starts Xvfb on display n; the pid once its socket exists, -1 if it exited (the display
/// was taken) or never came up.
int startServer(const std::string& xvfb, int n) {
  const std::string display = displayName(n);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const char* argv[] = {xvfb.c_str(),  display.c_str(), "-screen", "0",
                        "1280x800x24", "-nolisten",     "tcp",     nullptr};
  pid_t pid = -1;
  const int failed =
      posix_spawn(&pid, xvfb.c_str(), &actions, nullptr, const_cast<char**>(argv), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (failed) return -1;
  const std::filesystem::path socket = "/tmp/.X11-unix/X" + std::to_string(n);
  const auto deadline = std::chrono::steady_clock::now() + kStartTimeout;
  while (std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return -1;
    std::error_code ignored;
    if (std::filesystem::exists(socket, ignored) && lockOwner(n) == pid) return pid;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGTERM);
  ::waitpid(pid, nullptr, 0);
  return -1;
}

} // namespace

Result<std::unique_ptr<HeadlessDisplay>> HeadlessDisplay::ensure() {
  std::unique_ptr<HeadlessDisplay> out(new HeadlessDisplay);
  const char* existing = std::getenv("DISPLAY");
  if (existing && *existing) return out;
  const std::string xvfb = findXvfb();
  if (xvfb.empty())
    return Error{"", 0,
                 "no X display (DISPLAY is unset) and Xvfb is not installed: install the "
                 "xvfb package (apt-get install xvfb), or run under xvfb-run"};
  for (int n = kFirstDisplay; n < kFirstDisplay + kDisplaysToTry; ++n) {
    std::error_code ignored;
    if (std::filesystem::exists("/tmp/.X" + std::to_string(n) + "-lock", ignored)) continue;
    const int pid = startServer(xvfb, n);
    if (pid <= 0) continue;
    out->pid_ = pid;
    out->number_ = n;
    ::setenv("DISPLAY", displayName(n).c_str(), 1);
    return out;
  }
  return Error{"", 0,
               "Xvfb did not start on any display from :" + std::to_string(kFirstDisplay) +
                   " to :" + std::to_string(kFirstDisplay + kDisplaysToTry - 1)};
}

HeadlessDisplay::~HeadlessDisplay() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  ::waitpid(pid_, nullptr, 0);
  ::unsetenv("DISPLAY");
}

} // namespace twh::render
