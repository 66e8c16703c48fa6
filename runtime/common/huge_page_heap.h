#pragma once
// The allocator policy of a short-lived process that fills tens of
// megabytes once and exits (`kgrasp detect`: bundles, a camera frame,
// segmentation and detection buffers). On the project's VMs the first touch
// of a 4 KiB page costs about 20 us (a page fault): a process that touches
// 40 MB spends 200 ms in the kernel. With this policy the heap is grown once
// and backed by transparent huge pages (one fault per 2 MiB), and freed
// blocks are reused instead of being returned to the system and faulted in
// again.
//
// Process-wide state: call it once, from the command that wants it, before
// it starts threads. Not for long-running processes: the heap never shrinks.

#include <cstddef>
#include <cstdint>

namespace kg {

// What ReserveHugePageHeap obtained.
struct HugePageHeap {
  std::uintptr_t begin = 0;  // heap addresses [begin, end) advised for huge pages (2 MiB aligned),
  std::uintptr_t end = 0;    // empty when the heap did not grow or the kernel refused the advice
  std::size_t advised_bytes() const { return end - begin; }
};

// Sets the allocator to serve blocks of up to kMaxHeapBlock bytes from the
// heap (not from a mapping of their own), to keep freed memory for reuse, to
// use one arena for every thread (so that threads started later allocate from
// the same huge pages), grows the heap by about `bytes` and advises the kernel
// to back that range with transparent huge pages (madvise MADV_HUGEPAGE).
// Throws kg::ArgumentError unless 0 < bytes <= kMaxReserve.
HugePageHeap ReserveHugePageHeap(std::size_t bytes);

inline constexpr std::size_t kMaxHeapBlock = std::size_t{32}
                                             << 20;  // glibc's largest mmap threshold
inline constexpr std::size_t kMaxReserve = std::size_t{1} << 30;

}  // namespace kg
