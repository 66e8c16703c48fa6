#include "bench/stats/sample_stats.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(SampleStatsTest, MeanAndMedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(Mean({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(Median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(Median({7}), 7.0);
}

TEST(SampleStatsTest, PercentileTakesTheRoundedLinearRank) {
  const std::vector<double> v = {5, 1, 4, 2, 3};  // sorted: 1 2 3 4 5
  EXPECT_DOUBLE_EQ(Percentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Percentile(v, 0.95), 5.0);  // rank round(3.8) = 4
  EXPECT_DOUBLE_EQ(Percentile(v, 0.6), 3.0);   // rank round(2.4) = 2
  // The median it gives for an even count is the upper middle value.
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4}, 0.5), 3.0);
}

TEST(SampleStatsTest, NearestRankPercentileIsTheSmallestValueCoveringTheFraction) {
  std::vector<double> v;
  for (int i = 20; i >= 1; --i) v.push_back(i);
  EXPECT_DOUBLE_EQ(NearestRankPercentile(v, 0.95), 19.0);  // 19 of 20 values at or below
  EXPECT_DOUBLE_EQ(NearestRankPercentile(v, 0.5), 10.0);
  EXPECT_DOUBLE_EQ(NearestRankPercentile(v, 1.0), 20.0);
  EXPECT_DOUBLE_EQ(NearestRankPercentile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(NearestRankPercentile({1, 2, 3}, 0.95), 3.0);
}

TEST(SampleStatsTest, AnEmptySampleGivesZero) {
  EXPECT_EQ(Mean({}), 0.0);
  EXPECT_EQ(Median({}), 0.0);
  EXPECT_EQ(Percentile({}, 0.5), 0.0);
  EXPECT_EQ(NearestRankPercentile({}, 0.5), 0.0);
}

TEST(SampleStatsTest, AFractionOutsideZeroToOneIsAnError) {
  EXPECT_THROW(Percentile({1, 2}, -0.1), ArgumentError);
  EXPECT_THROW(Percentile({1, 2}, 1.5), ArgumentError);
  EXPECT_THROW(NearestRankPercentile({1, 2}, 2.0), ArgumentError);
}

}  // namespace
}  // namespace kg
