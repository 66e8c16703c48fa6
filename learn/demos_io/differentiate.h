#pragma once
// Local quadratic least-squares fits of sampled positions (Savitzky-Golay for
// non-uniform sample times): at each sample a quadratic is fitted to the 2h+1
// samples around it (the window is shifted inwards at the ends); its value
// smooths the positions, its slope differentiates them.

#include <Eigen/Core>

namespace kg {

// t: (N) strictly increasing, N >= 3. x: (D x N). Returns (D x N) dx/dt.
// half_window h >= 1; the window is min(2h+1, N) samples.
Eigen::MatrixXd SmoothDerivative(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                                 int half_window);

// The same fit's value at each sample: (D x N) smoothed positions.
Eigen::MatrixXd SmoothPositions(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                                int half_window);

}  // namespace kg
