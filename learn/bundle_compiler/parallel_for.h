#pragma once
// Runs fn(0) .. fn(n - 1) on up to `threads` threads (the caller's among
// them), each index once, in no particular order. The first exception a call
// throws is rethrown here once every thread has stopped; the remaining
// indices are then skipped. fn must be safe to call concurrently.

#include <functional>

namespace kg {

void ParallelFor(int n, int threads, const std::function<void(int)>& fn);

// Threads the offline builders use: the machine's cores (at least 1).
int DefaultBuildThreads();

}  // namespace kg
