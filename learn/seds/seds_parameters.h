#pragma once
// The unconstrained parametrisation SEDS is optimised in. Per component k:
//   logit a_k            priors pi = softmax(a)
//   mean mu_k (D)        gating mean                       } only when the
//   L_k (D(D+1)/2)       lower Cholesky factor of the      } gating is
//                        gating covariance, log diagonal   } optimised
//   B_k (D x D)          A_k = -(B_k B_k^T + eps I) + (C_k - C_k^T)
//   C_k (D(D-1)/2)       strictly lower triangle
//   M_k (D(D+1)/2)       likelihood objective only: lower Cholesky factor of
//                        the velocity covariance given x, log diagonal
// Every parameter vector maps to A_k + A_k^T = -2 (B_k B_k^T + eps I) <= -2 eps I:
// the stable set, exactly, by construction. Packed component after component,
// each block in the order above, matrices row-major.

#include <Eigen/Core>
#include <vector>

namespace kg {

enum class SedsObjective {
  kMse,         // mean squared velocity error (SEDS's default)
  kLikelihood,  // negative log-likelihood of the joint (x, xdot) mixture
};

// "mse" or "likelihood" (the names of SedsModel::objective and the CLI).
const char* ToString(SedsObjective objective);

// Which scalars the parameter vector holds.
struct SedsLayout {
  int dim = 2;             // D, 1..6
  int num_components = 1;  // K
  SedsObjective objective = SedsObjective::kMse;
  bool optimize_gating = true;  // false: means and covariances are held fixed

  int BlockSize() const;  // scalars per component
  int Size() const { return num_components * BlockSize(); }
};

struct SedsParameters {
  Eigen::VectorXd logits;          // (K)
  Eigen::MatrixXd means;           // (D x K)
  std::vector<Eigen::MatrixXd> L;  // K of (D x D) lower triangular, positive diagonal
  std::vector<Eigen::MatrixXd> B;  // K of (D x D)
  std::vector<Eigen::MatrixXd> C;  // K of (D x D), only the strictly lower part is used
  std::vector<Eigen::MatrixXd> M;  // K of (D x D) lower, positive diagonal (likelihood only)
};

// theta: layout.Size() values.
void PackSedsParameters(const SedsParameters& p, const SedsLayout& layout, double* theta);
// With a fixed gating the means and L are copied from `fixed`.
SedsParameters UnpackSedsParameters(const double* theta, const SedsLayout& layout,
                                    const SedsParameters& fixed);

// A = -(B B^T + eps I) + (lower(C) - lower(C)^T), with lower() the strictly
// lower triangle.
Eigen::MatrixXd StableMatrix(const Eigen::MatrixXd& B, const Eigen::MatrixXd& C, double eps);

// The (B, C) of the stable matrix closest to A in the symmetric part: the
// eigenvalues of (A + A^T)/2 above -(eps + floor) are moved to -(eps + floor)
// (floor > 0 keeps B full rank so no column of B starts at a stationary point),
// the skew part is kept.
void StableFactors(const Eigen::MatrixXd& A, double eps, double floor, Eigen::MatrixXd* B,
                   Eigen::MatrixXd* C);

}  // namespace kg
