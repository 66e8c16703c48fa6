#include "bench/experiment/wilson_interval.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(WilsonIntervalTest, MatchesTabulatedValues) {
  const Interval a = WilsonInterval(50, 100);
  EXPECT_NEAR(a.low, 0.4038, 1e-4);
  EXPECT_NEAR(a.high, 0.5962, 1e-4);
  const Interval b = WilsonInterval(10, 10);
  EXPECT_NEAR(b.low, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(b.high, 1.0);
  const Interval c = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(c.low, 0.0);
  EXPECT_NEAR(c.high, 0.2775, 1e-4);
  EXPECT_THROW(WilsonInterval(3, 2), ArgumentError);
}

}  // namespace
}  // namespace kg
