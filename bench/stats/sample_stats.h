#pragma once
// Summary statistics of a sample of measurements (times, errors), as the
// benchmarks report them. Every function takes the sample in any order and
// returns 0 for an empty one.

#include <vector>

namespace kg {

// The arithmetic mean, summed in the given order.
double Mean(const std::vector<double>& values);

// The middle value; the mean of the two middle values for an even count.
double Median(std::vector<double> values);

// The value at rank round(p (n - 1)) of the sorted sample (0-based): p = 0
// gives the minimum, p = 1 the maximum. Throws kg::ArgumentError unless
// 0 <= p <= 1.
double Percentile(std::vector<double> values, double p);

// The nearest-rank percentile: the smallest value with at least p n values
// at or below it (rank max(1, ceil(p n)), 1-based). Throws kg::ArgumentError
// unless 0 <= p <= 1.
double NearestRankPercentile(std::vector<double> values, double p);

}  // namespace kg
