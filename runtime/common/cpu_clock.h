#pragma once
// CPU-time clocks for timings that should not depend on what else the
// machine runs: the CPU time the calling thread (one core's cost) or the
// whole process (all threads) has consumed. Monotonic, nanosecond
// resolution; the origin is arbitrary (the thread's or process's start), so
// only differences mean anything.

namespace kg {

// CPU time consumed by the calling thread, seconds (CLOCK_THREAD_CPUTIME_ID).
double ThreadCpuSeconds();
// CPU time consumed by every thread of the process, seconds
// (CLOCK_PROCESS_CPUTIME_ID).
double ProcessCpuSeconds();

// The same two clocks in milliseconds.
inline double ThreadCpuMs() { return 1e3 * ThreadCpuSeconds(); }
inline double ProcessCpuMs() { return 1e3 * ProcessCpuSeconds(); }

}  // namespace kg
