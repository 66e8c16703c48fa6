#include "learn/demos_io/demo_set.h"

#include "runtime/common/error.h"

namespace kg {

int DemoSet::num_samples() const {
  int n = 0;
  for (const auto& d : demos) n += static_cast<int>(d.t.size());
  return n;
}

void StackSamples(const std::vector<Demo>& demos, int stride, Eigen::MatrixXd* X,
                  Eigen::MatrixXd* Xdot) {
  KG_CHECK_ARG(stride >= 1, "stride must be >= 1, got ", stride);
  KG_CHECK_ARG(!demos.empty(), "no demos");
  const int D = static_cast<int>(demos.front().x.rows());
  int total = 0;
  for (const auto& d : demos) {
    KG_CHECK_ARG(d.x.rows() == D && d.xdot.rows() == D && d.xdot.cols() == d.x.cols(), "demo ",
                 d.id, " has inconsistent sizes");
    total += static_cast<int>((d.x.cols() + stride - 1) / stride);
  }
  X->resize(D, total);
  Xdot->resize(D, total);
  int col = 0;
  for (const auto& d : demos) {
    for (int i = 0; i < d.x.cols(); i += stride, ++col) {
      X->col(col) = d.x.col(i);
      Xdot->col(col) = d.xdot.col(i);
    }
  }
}

std::vector<Demo> SelectDemos(const std::vector<Demo>& demos, const std::vector<int>& indices) {
  std::vector<Demo> out;
  for (int i : indices) {
    KG_CHECK_ARG(i >= 0 && i < static_cast<int>(demos.size()), "demo index ", i, " outside [0, ",
                 demos.size(), ")");
    out.push_back(demos[i]);
  }
  return out;
}

}  // namespace kg
