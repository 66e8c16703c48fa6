#include "learn/demos_io/differentiate.h"

#include <Eigen/Dense>
#include <algorithm>

#include "runtime/common/error.h"

namespace kg {
namespace {

// Row `order` (0: value, 1: slope) of the local quadratic fit at every sample.
Eigen::MatrixXd LocalQuadratic(const Eigen::VectorXd& t, const Eigen::MatrixXd& x, int half_window,
                               int order) {
  const int N = static_cast<int>(t.size());
  KG_CHECK_ARG(N >= 3, "need >= 3 samples, got ", N);
  KG_CHECK_ARG(x.cols() == N, "x has ", x.cols(), " columns, t has ", N, " samples");
  KG_CHECK_ARG(half_window >= 1, "half_window must be >= 1, got ", half_window);
  const int w = std::min(2 * half_window + 1, N);
  Eigen::MatrixXd out(x.rows(), N);
  for (int i = 0; i < N; ++i) {
    const int lo = std::clamp(i - w / 2, 0, N - w);
    // Least squares on p(s) = a + b s + c s^2, s = (t - t_i) / scale; slope b / scale.
    const double scale = std::max(t(lo + w - 1) - t(lo), 1e-300);
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3, x.rows());
    for (int j = lo; j < lo + w; ++j) {
      const double s = (t(j) - t(i)) / scale;
      const Eigen::Vector3d phi(1.0, s, s * s);
      M += phi * phi.transpose();
      rhs += phi * x.col(j).transpose();
    }
    const Eigen::MatrixXd coef = M.ldlt().solve(rhs);
    out.col(i) = order == 0 ? Eigen::VectorXd(coef.row(0).transpose())
                            : Eigen::VectorXd(coef.row(1).transpose() / scale);
  }
  return out;
}

}  // namespace

Eigen::MatrixXd SmoothDerivative(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                                 int half_window) {
  return LocalQuadratic(t, x, half_window, 1);
}

Eigen::MatrixXd SmoothPositions(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                                int half_window) {
  return LocalQuadratic(t, x, half_window, 0);
}

}  // namespace kg
