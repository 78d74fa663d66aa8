#include "app/cli/CommandLine.h"
#include "app/ml/MlCommands.h"
#include "core/models/FingerModel.h"

#include <algorithm>
#include <thread>

namespace twh::cli {

int configureThreads(int requested) {
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = requested > 0 ? requested : std::min(2, cores);
  setComputeThreads(threads);
  return threads;
}

std::optional<std::uint64_t> seedOption(const CommandLine& cmd, std::string& error) {
  if (!cmd.has("seed")) return 1;
  const auto seed = cmd.number("seed", 0, 9007199254740992.0, error);
  if (!seed) return std::nullopt;
  return std::uint64_t(*seed);
}

std::optional<int> threadsOption(const CommandLine& cmd, std::string& error) {
  if (!cmd.has("threads")) return 0;
  const auto threads = cmd.number("threads", 1, 64, error);
  if (!threads) return std::nullopt;
  return int(*threads);
}

} // namespace twh::cli
