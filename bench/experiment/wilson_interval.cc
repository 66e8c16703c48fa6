#include "bench/experiment/wilson_interval.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

Interval WilsonInterval(int successes, int trials, double z) {
  KG_CHECK_ARG(trials >= 0 && successes >= 0 && successes <= trials, "need 0 <= successes (",
               successes, ") <= trials (", trials, ")");
  KG_CHECK_ARG(z > 0.0, "z must be positive");
  if (trials == 0) return {0.0, 1.0};
  const double n = trials, p = successes / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace kg
