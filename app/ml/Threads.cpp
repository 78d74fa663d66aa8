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

} // namespace twh::cli
