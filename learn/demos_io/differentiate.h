#pragma once
// A smoothing differentiator for sampled positions: at each sample, a
// quadratic is fitted by least squares to the 2h+1 samples around it (the
// window is shifted inwards at the ends) and its slope is taken. Works for
// non-uniform sample times.

#include <Eigen/Core>

namespace kg {

// t: (N) strictly increasing, N >= 3. x: (D x N). Returns (D x N) dx/dt.
// half_window h >= 1; the window is min(2h+1, N) samples.
Eigen::MatrixXd SmoothDerivative(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                                 int half_window);

}  // namespace kg
