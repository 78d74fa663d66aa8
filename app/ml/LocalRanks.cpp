#include "app/ml/LocalRanks.h"

#include <arpa/inet.h>
#include <chrono>
#include <csignal>
#include <iostream>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace twh::cli {

namespace {

/// A TCP port on 127.0.0.1 that was free a moment ago (0 when none could be found).
int freeLoopbackPort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return 0;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  int port = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0)
    port = ntohs(address.sin_port);
  ::close(fd);
  return port;
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv("/proc/self/exe", argv.data());
  std::perror("twh train --nproc: cannot start a rank");
  ::_exit(127);
}

} // namespace

int runLocalRanks(int processes, const std::vector<std::string>& trainArgs, double graceSeconds) {
  const int port = freeLoopbackPort();
  if (port == 0) {
    std::cerr << "twh: train --nproc: no free TCP port on 127.0.0.1 for the rendezvous\n";
    return 2;
  }
  std::vector<pid_t> ranks;
  for (int r = 0; r < processes; ++r) {
    std::vector<std::string> args{"twh-ml", "train"};
    args.insert(args.end(), trainArgs.begin(), trainArgs.end());
    std::string master = "127.0.0.1:";
    master += std::to_string(port);
    args.insert(args.end(), {"--world-size", std::to_string(processes), "--rank", std::to_string(r),
                             "--master", master});
    ranks.push_back(spawn(args));
  }
  int status = 0, running = processes;
  bool failed = false;
  auto firstFailure = std::chrono::steady_clock::now();
  while (running > 0) {
    int raw = 0;
    const pid_t done = ::waitpid(-1, &raw, WNOHANG);
    if (done <= 0) {
      if (failed && std::chrono::steady_clock::now() - firstFailure >
                        std::chrono::duration<double>(graceSeconds)) {
        for (std::size_t r = 0; r < ranks.size(); ++r)
          if (ranks[r] > 0) {
            std::cerr << "twh: train --nproc: rank " << r << " did not stop in time; killing it\n";
            ::kill(ranks[r], SIGKILL);
          }
        failed = false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      continue;
    }
    for (std::size_t r = 0; r < ranks.size(); ++r) {
      if (ranks[r] != done) continue;
      ranks[r] = 0;
      --running;
      const int code = WIFEXITED(raw) ? WEXITSTATUS(raw) : 1;
      if (code == 0) break;
      if (WIFSIGNALED(raw))
        std::cerr << "twh: train --nproc: rank " << r << " was killed by signal " << WTERMSIG(raw)
                  << "\n";
      else
        std::cerr << "twh: train --nproc: rank " << r << " failed (exit " << code << ")\n";
      if (status == 0) {
        status = code;
        failed = true;
        firstFailure = std::chrono::steady_clock::now();
      }
    }
  }
  return status;
}

} // namespace twh::cli
