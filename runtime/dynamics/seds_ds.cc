#include "runtime/dynamics/seds_ds.h"

#include "runtime/common/error.h"

namespace kg {
namespace {

const SedsModel& CheckedModel(const SedsModel& m, bool require_certified) {
  std::string error;
  KG_CHECK_ARG(IsValid(m, &error), "invalid SEDS model: ", error);
  KG_CHECK_ARG(!require_certified || PassesEigenvalueCheck(m, &error),
               "SEDS model fails check (a): ", error);
  return m;
}

}  // namespace

SedsDs::SedsDs(SedsModel model, bool require_certified)
    : model_(std::move(model)),
      gating_(CheckedModel(model_, require_certified).gating),
      target_(model_.target) {
  for (const auto& A : model_.A) A_.emplace_back(A);
}

void SedsDs::Velocity(const double* x, double* xdot) const {
  const int D = dim();
  const int K = model_.num_components();
  double h[kMaxDsComponents];
  gating_.Weights(x, h);
  double e[kMaxDsDim];
  for (int i = 0; i < D; ++i) {
    e[i] = x[i] - target_[i];
    xdot[i] = 0;
  }
  for (int k = 0; k < K; ++k) {
    const SmallMatrix& A = A_[k];
    for (int i = 0; i < D; ++i) {
      double v = 0;
      for (int j = 0; j < D; ++j) v += A(i, j) * e[j];
      xdot[i] += h[k] * v;
    }
  }
}

Eigen::VectorXd SedsDs::Velocity(const Eigen::VectorXd& x) const {
  KG_CHECK_ARG(x.size() == dim(), "x has size ", x.size(), ", expected ", dim());
  Eigen::VectorXd xdot(dim());
  Velocity(x.data(), xdot.data());
  return xdot;
}

}  // namespace kg
