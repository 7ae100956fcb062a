// Fork-join over independent items on the machine's cores. Callers make the
// result independent of the thread count (fixed chunks, per-item outputs).
#pragma once

#include <functional>

namespace lastresort::internal {

// Threads to use for `n` items when `requested` (<= 0: every core) are allowed.
int worker_count(int n, int requested);

// Runs body(i, worker) for every i in [0, n) on `workers` threads (worker in
// [0, workers); the caller's thread is worker 0). Rethrows the first exception
// (in worker order) once every thread has stopped.
void parallel_for(int n, int workers, const std::function<void(int, int)>& body);

}  // namespace lastresort::internal
