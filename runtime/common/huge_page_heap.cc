#include "runtime/common/huge_page_heap.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>

#include "runtime/common/error.h"

namespace kg {

HugePageHeap ReserveHugePageHeap(std::size_t bytes) {
  KG_CHECK_ARG(bytes > 0 && bytes <= kMaxReserve, "bytes must be in (0, ", kMaxReserve, "], got ",
               bytes);
  mallopt(M_ARENA_MAX, 1);
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMaxHeapBlock));
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
  mallopt(M_TOP_PAD, static_cast<int>(bytes));
  // A block larger than the free top of the heap makes malloc extend the
  // heap by the block and the pad at once; freed, it stays the heap's top.
  const std::uintptr_t before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::size_t probe_size = mallinfo2().keepcost + 1;
  HugePageHeap heap;
  if (probe_size >= kMaxHeapBlock) return heap;
  void* volatile probe = std::malloc(probe_size);  // volatile: the pair must not be optimised away
  std::free(probe);
  const std::uintptr_t after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = (before + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t end = after & ~(kHugePage - 1);
  if (end <= begin || madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) != 0)
    return heap;
  heap.begin = begin;
  heap.end = end;
  return heap;
}

}  // namespace kg
