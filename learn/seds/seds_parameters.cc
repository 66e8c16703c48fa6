#include "learn/seds/seds_parameters.h"

#include <Eigen/Eigenvalues>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {
namespace {

int Tri(int d) { return d * (d + 1) / 2; }

void PackLowerLogDiag(const Eigen::MatrixXd& L, double*& out) {
  for (int i = 0; i < L.rows(); ++i) {
    for (int j = 0; j <= i; ++j) *out++ = i == j ? std::log(L(i, i)) : L(i, j);
  }
}

Eigen::MatrixXd UnpackLowerLogDiag(int D, const double*& in) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(D, D);
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j <= i; ++j) L(i, j) = i == j ? std::exp(*in++) : *in++;
  }
  return L;
}

}  // namespace

int SedsLayout::BlockSize() const {
  const int D = dim;
  return 1 + (optimize_gating ? D + Tri(D) : 0) + D * D + D * (D - 1) / 2 +
         (objective == SedsObjective::kLikelihood ? Tri(D) : 0);
}

void PackSedsParameters(const SedsParameters& p, const SedsLayout& layout, double* theta) {
  const int K = layout.num_components;
  const int D = layout.dim;
  const bool lik = layout.objective == SedsObjective::kLikelihood;
  KG_CHECK_ARG(p.logits.size() == K && static_cast<int>(p.B.size()) == K &&
                   static_cast<int>(p.C.size()) == K,
               "parameters do not match the layout (K = ", K, ")");
  KG_CHECK_ARG(!layout.optimize_gating || (p.means.rows() == D && p.means.cols() == K &&
                                           static_cast<int>(p.L.size()) == K),
               "optimised gating needs K means and factors L");
  KG_CHECK_ARG(!lik || static_cast<int>(p.M.size()) == K, "likelihood needs K factors M");
  double* out = theta;
  for (int k = 0; k < K; ++k) {
    *out++ = p.logits(k);
    if (layout.optimize_gating) {
      for (int i = 0; i < D; ++i) *out++ = p.means(i, k);
      PackLowerLogDiag(p.L[k], out);
    }
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) *out++ = p.B[k](i, j);
    }
    for (int i = 1; i < D; ++i) {
      for (int j = 0; j < i; ++j) *out++ = p.C[k](i, j);
    }
    if (lik) PackLowerLogDiag(p.M[k], out);
  }
}

SedsParameters UnpackSedsParameters(const double* theta, const SedsLayout& layout,
                                    const SedsParameters& fixed) {
  const int K = layout.num_components;
  const int D = layout.dim;
  KG_CHECK_ARG(layout.optimize_gating || (fixed.means.rows() == D && fixed.means.cols() == K &&
                                          static_cast<int>(fixed.L.size()) == K),
               "a fixed gating needs K means and factors L in `fixed`");
  SedsParameters p;
  p.logits.resize(K);
  p.means.resize(D, K);
  const double* in = theta;
  for (int k = 0; k < K; ++k) {
    p.logits(k) = *in++;
    if (layout.optimize_gating) {
      for (int i = 0; i < D; ++i) p.means(i, k) = *in++;
      p.L.push_back(UnpackLowerLogDiag(D, in));
    } else {
      p.means.col(k) = fixed.means.col(k);
      p.L.push_back(fixed.L[k]);
    }
    Eigen::MatrixXd B(D, D);
    for (int i = 0; i < D; ++i) {
      for (int j = 0; j < D; ++j) B(i, j) = *in++;
    }
    p.B.push_back(B);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(D, D);
    for (int i = 1; i < D; ++i) {
      for (int j = 0; j < i; ++j) C(i, j) = *in++;
    }
    p.C.push_back(C);
    if (layout.objective == SedsObjective::kLikelihood) p.M.push_back(UnpackLowerLogDiag(D, in));
  }
  return p;
}

Eigen::MatrixXd StableMatrix(const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double eps) {
  const Eigen::MatrixXd Cl = C.triangularView<Eigen::StrictlyLower>();
  return -(B * B.transpose()) - eps * Eigen::MatrixXd::Identity(B.rows(), B.rows()) + Cl -
         Cl.transpose();
}

void StableFactors(const Eigen::MatrixXd& A, double eps, double floor, Eigen::MatrixXd* B,
                   Eigen::MatrixXd* C) {
  const Eigen::MatrixXd S = 0.5 * (A + A.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S);
  const Eigen::VectorXd d = (-es.eigenvalues().array() - eps).max(floor).sqrt();
  *B = es.eigenvectors() * d.asDiagonal();
  *C = Eigen::MatrixXd(0.5 * (A - A.transpose())).triangularView<Eigen::StrictlyLower>();
}

const char* ToString(SedsObjective objective) {
  return objective == SedsObjective::kMse ? "mse" : "likelihood";
}

}  // namespace kg
