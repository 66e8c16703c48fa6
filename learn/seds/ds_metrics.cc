#include "learn/seds/ds_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "runtime/common/error.h"

namespace kg {
namespace {

void CheckData(const SedsDs& ds, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot) {
  KG_CHECK_ARG(
      X.rows() == ds.dim() && Xdot.rows() == ds.dim() && X.cols() == Xdot.cols() && X.cols() > 0,
      "X and Xdot must both be ", ds.dim(), " x N with N > 0");
}

}  // namespace

double VelocityRmse(const SedsDs& ds, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot) {
  CheckData(ds, X, Xdot);
  Eigen::VectorXd f(ds.dim());
  double sum = 0;
  for (int n = 0; n < X.cols(); ++n) {
    ds.Velocity(X.col(n).data(), f.data());
    sum += std::sqrt((f - Xdot.col(n)).squaredNorm() / ds.dim());
  }
  return sum / X.cols();
}

double EdotError(const SedsDs& ds, const Eigen::MatrixXd& X, const Eigen::MatrixXd& Xdot) {
  CheckData(ds, X, Xdot);
  Eigen::VectorXd f(ds.dim());
  double sum = 0;
  int count = 0;
  for (int n = 0; n < X.cols(); ++n) {
    ds.Velocity(X.col(n).data(), f.data());
    const double nf = f.norm();
    const double nv = Xdot.col(n).norm();
    if (nf == 0 || nv == 0) continue;
    sum += std::abs(1.0 - f.dot(Xdot.col(n)) / (nf * nv));
    ++count;
  }
  return count > 0 ? sum / count : 0.0;
}

DtwAlignment AlignDtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  KG_CHECK_ARG(a.rows() == b.rows() && a.cols() > 0 && b.cols() > 0,
               "a and b must have the same number of rows and at least one column");
  const int na = static_cast<int>(a.cols());
  const int nb = static_cast<int>(b.cols());
  const double inf = std::numeric_limits<double>::infinity();
  // Cost and number of pairs of the best alignment ending at each cell.
  std::vector<double> prev(nb + 1, inf), cur(nb + 1, inf);
  std::vector<int> prev_len(nb + 1, 0), cur_len(nb + 1, 0);
  prev[0] = 0;
  for (int i = 1; i <= na; ++i) {
    cur[0] = inf;
    for (int j = 1; j <= nb; ++j) {
      const double d = (a.col(i - 1) - b.col(j - 1)).norm();
      double best = prev[j - 1];
      int len = prev_len[j - 1];
      if (prev[j] < best) {
        best = prev[j];
        len = prev_len[j];
      }
      if (cur[j - 1] < best) {
        best = cur[j - 1];
        len = cur_len[j - 1];
      }
      cur[j] = d + best;
      cur_len[j] = len + 1;
    }
    std::swap(prev, cur);
    std::swap(prev_len, cur_len);
  }
  return {prev[nb], prev_len[nb]};
}

double DtwDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return AlignDtw(a, b).cost;
}

}  // namespace kg
