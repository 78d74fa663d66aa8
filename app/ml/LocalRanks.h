#pragma once

#include <string>
#include <vector>

namespace twh::cli {

/// `twh train --nproc N`: runs N ranks of a data-parallel job on this machine, each as
/// `twh-ml train ARGS --world-size N --rank R --master 127.0.0.1:PORT` (a free port),
/// their output going to this process's streams, and waits for all of them. When one
/// fails, the others get `graceSeconds` to stop on their own (they detect the loss
/// within their collective timeout) before they are killed. Returns 0 when every rank
/// succeeded, else the exit status of the first rank that failed (1 for a signal).
int runLocalRanks(int processes, const std::vector<std::string>& trainArgs, double graceSeconds);

} // namespace twh::cli
