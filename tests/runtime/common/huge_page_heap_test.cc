// The huge-page heap: the reserved range is advised for transparent huge
// pages, large blocks allocated afterwards come from it, and a freed block is
// reused rather than returned to the system.

#include "runtime/common/huge_page_heap.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

// AddressSanitizer replaces glibc's malloc, whose policy the heap sets.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kGlibcMalloc = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kGlibcMalloc = false;
#else
constexpr bool kGlibcMalloc = true;
#endif
#else
constexpr bool kGlibcMalloc = true;
#endif

bool TransparentHugePagesOff() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text;
  std::getline(in, text);
  return !in || text.find("[never]") != std::string::npos;
}

// The THPeligible flag of the mapping that holds `address` (-1 if not found).
int ThpEligible(std::uintptr_t address) {
  std::ifstream in("/proc/self/smaps");
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    unsigned long lo = 0, hi = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx ", &lo, &hi) == 2 && line.find(':') > line.find(' ')) {
      inside = lo <= address && address < hi;
    } else if (inside && line.rfind("THPeligible:", 0) == 0) {
      return std::stoi(line.substr(12));
    }
  }
  return -1;
}

TEST(HugePageHeap, LargeBlocksComeFromTheAdvisedRange) {
  if (!kGlibcMalloc) GTEST_SKIP() << "AddressSanitizer replaces glibc's allocator";
  if (TransparentHugePagesOff()) GTEST_SKIP() << "transparent huge pages are off on this machine";
  const HugePageHeap heap = ReserveHugePageHeap(std::size_t{16} << 20);
  ASSERT_GE(heap.advised_bytes(), std::size_t{12} << 20);
  EXPECT_EQ(heap.begin % (std::size_t{2} << 20), 0u);
  EXPECT_EQ(ThpEligible(heap.begin), 1);
  // 6 MiB: above glibc's default mmap threshold, so without the policy the
  // block would get a mapping of its own.
  std::vector<char> block(std::size_t{6} << 20, 1);
  const auto p = reinterpret_cast<std::uintptr_t>(block.data());
  EXPECT_LT(p, heap.end);
  EXPECT_LE(p + block.size(), heap.end);
}

TEST(HugePageHeap, ReusesAFreedBlock) {
  if (!kGlibcMalloc) GTEST_SKIP() << "AddressSanitizer replaces glibc's allocator";
  ReserveHugePageHeap(std::size_t{8} << 20);
  const std::uintptr_t first =
      reinterpret_cast<std::uintptr_t>(std::vector<char>(std::size_t{3} << 20).data());
  const std::uintptr_t second =
      reinterpret_cast<std::uintptr_t>(std::vector<char>(std::size_t{3} << 20).data());
  EXPECT_EQ(first, second);
}

TEST(HugePageHeap, RejectsASizeOutOfRange) {
  EXPECT_THROW(ReserveHugePageHeap(0), ArgumentError);
  EXPECT_THROW(ReserveHugePageHeap(kMaxReserve + 1), ArgumentError);
}

}  // namespace
}  // namespace kg
