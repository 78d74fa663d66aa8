#pragma once

#include "core/Error.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

// Data-parallel training across processes over PyTorch's c10d (a TCPStore rendezvous at
// the master, ProcessGroupGloo collectives), behind a torch-free header. The c10d code
// lives in DataParallel.cpp only.

namespace twh {

/// Where this process stands in a job and how to reach the others.
struct DataParallelOptions {
  int worldSize = 1;
  int rank = 0;
  std::string masterHost = "127.0.0.1"; ///< rank 0 serves the rendezvous store here
  int masterPort = 29500;
  /// How long a collective (and the rendezvous) waits for the others before failing.
  std::chrono::milliseconds timeout{60000};
};

/// One process of a data-parallel job. Every collective returns an Error when another
/// process died, the network broke or the timeout passed; the error names the ranks that
/// did not arrive (or the master when the rendezvous store itself is gone).
class DataParallel {
public:
  /// Joins the job: rank 0 serves the store at masterHost:masterPort, every rank connects
  /// and builds the Gloo group. Refuses a rank outside 0..worldSize-1, and fails when the
  /// others do not arrive within the timeout.
  static Result<std::unique_ptr<DataParallel>> connect(const DataParallelOptions& options);
  ~DataParallel();

  int rank() const;
  int worldSize() const;
  /// Sums the floats in place over all processes (buckets of at most 4M floats).
  Result<Done> sum(const std::vector<std::span<float>>& parts);
  /// Sums a few doubles in place over all processes (losses, counts).
  Result<Done> sum(std::span<double> values);
  /// Replaces every process's floats by rank 0's.
  Result<Done> broadcast(const std::vector<std::span<float>>& parts);
  /// Seeds libtorch's CPU generator of ranks other than 0 from (seed, rank, step), so
  /// that the ranks draw different training noise (VRNN) reproducibly.
  void separateRandomStreams(std::uint64_t seed, std::uint64_t step);
  /// Wall-clock seconds spent in collectives so far.
  double communicationSeconds() const;

private:
  struct Impl;
  explicit DataParallel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

} // namespace twh
