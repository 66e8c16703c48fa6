#include "bench/stats/sample_stats.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "runtime/common/error.h"

namespace kg {

double Mean(const std::vector<double>& values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double Percentile(std::vector<double> values, double p) {
  KG_CHECK_ARG(p >= 0.0 && p <= 1.0, "p must be in [0, 1], got ", p);
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return values[std::min(n - 1, static_cast<std::size_t>(p * static_cast<double>(n - 1) + 0.5))];
}

double NearestRankPercentile(std::vector<double> values, double p) {
  KG_CHECK_ARG(p >= 0.0 && p <= 1.0, "p must be in [0, 1], got ", p);
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const auto rank =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(p * static_cast<double>(n))));
  return values[std::min(n, rank) - 1];
}

}  // namespace kg
