#pragma once
// The Wilson score interval of a binomial proportion.

namespace kg {

struct Interval {
  double low = 0.0;
  double high = 1.0;
};

// The two-sided Wilson interval of `successes` out of `trials` at normal
// quantile z (1.959964 for 95%). [0, 1] for zero trials. Throws
// kg::ArgumentError unless 0 <= successes <= trials and z > 0.
Interval WilsonInterval(int successes, int trials, double z = 1.959963984540054);

}  // namespace kg
