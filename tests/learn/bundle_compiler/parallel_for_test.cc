#include "learn/bundle_compiler/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace kg {
namespace {

TEST(ParallelFor, CallsEveryIndexOnceOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 5}) {
    std::vector<std::atomic<int>> calls(1000);
    ParallelFor(1000, threads, [&](int i) { ++calls[i]; });
    for (const auto& c : calls) EXPECT_EQ(c.load(), 1);
  }
  ParallelFor(0, 2, [](int) { FAIL(); });
}

TEST(ParallelFor, RethrowsTheFirstException) {
  std::atomic<int> done{0};
  EXPECT_THROW(ParallelFor(100, 2,
                           [&](int i) {
                             if (i == 10) throw std::runtime_error("ten");
                             ++done;
                           }),
               std::runtime_error);
  EXPECT_LT(done.load(), 100);
}

}  // namespace
}  // namespace kg
