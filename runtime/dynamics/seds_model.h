#pragma once
// A Gaussian-gated linear dynamical system, as learned offline and evaluated
// by the runtime:
//   xdot = f(x) = sum_k h_k(x) A_k (x - x*),
// with h_k the posterior weights of a Gaussian mixture over positions and
// every A_k^T P + P A_k negative definite for one symmetric positive definite
// P, so V(x) = (x - x*)^T P (x - x*) decreases along every trajectory and x*
// is globally asymptotically stable. Two learners write it: SEDS
// (Khansari-Zadeh & Billard 2011; P = I, so A_k + A_k^T < 0) and LPV-DS
// (Figueroa & Billard 2018; P learned from the demonstrations).
//
// Bundle group layout (the /seds section, kSedsSection in
// runtime/bundle/bundle_sections.h, and /cds/master, /cds/slave):
//   @kind "seds" or "lpvds", @dim, @num_components, @margin (1/s), @objective,
//   @lpvds_version (lpvds only: kLpvDsVersion),
//   @verified (1, or 0 for a model its learner could not verify and wrote only
//   because --allow-unverified was given; absent in older bundles: 1)
//   priors (K), means (K x D), covariances (K*D x D)   the gating mixture
//   A (K*D x D)       rows [k*D, (k+1)*D) hold A_k, 1/s
//   target (D)        x*
//   data_min, data_max (D)   bounding box of the training positions
//   demo_starts (M x D)      first position of every training demo
//   P (D x D)         lpvds only: the Lyapunov matrix (SEDS: the identity)

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/bundle/h5.h"
#include "runtime/dynamics/gaussian_mixture.h"

namespace kg {

// The layout version of an "lpvds" group (@lpvds_version); a reader refuses
// any other.
inline constexpr int kLpvDsVersion = 1;

struct SedsModel {
  GaussianMixture gating;          // over positions: D dims, K components
  std::vector<Eigen::MatrixXd> A;  // K of (D x D), 1/s
  Eigen::VectorXd target;          // (D) attractor x*, model frame
  double margin = 0;               // 1/s: eigmax(A_k^T P + P A_k) < -margin for every k
  Eigen::MatrixXd lyapunov;        // (D x D) P, symmetric positive definite; empty: the identity
  std::string kind = "seds";       // the learner: "seds" (P = I) or "lpvds" (P learned)
  Eigen::VectorXd data_min;        // (D) lower corner of the training positions
  Eigen::VectorXd data_max;        // (D) upper corner of the training positions
  Eigen::MatrixXd demo_starts;     // (D x M) first positions of the training demos
  std::string objective = "mse";   // how it was fitted: "mse" or "likelihood"
  bool verified = true;            // false: failed its learner's verification (see @verified)

  int dim() const { return gating.dim(); }
  int num_components() const { return gating.num_components(); }
  // P as a matrix (the identity when `lyapunov` is empty).
  Eigen::MatrixXd LyapunovMatrix() const;
};

// Largest eigenvalue of A + A^T for a square A.
double MaxEigenvalueOfSymmetricPart(const Eigen::MatrixXd& A);
// Largest eigenvalue of A^T P + P A for square A and P of the same size.
double MaxLyapunovEigenvalue(const Eigen::MatrixXd& A, const Eigen::MatrixXd& P);

// Structural validity: sizes, finite values, a valid gating mixture,
// margin > 0, data_min <= data_max, kind "seds" (P empty or I) or "lpvds"
// (P symmetric positive definite). Does not test stability.
bool IsValid(const SedsModel& model, std::string* error);

// Check (a) of the verification: every A_k^T P + P A_k has its largest
// eigenvalue below -margin. On failure `error` names the component.
bool PassesEigenvalueCheck(const SedsModel& model, std::string* error);

// Writes the group layout above. Throws kg::ArgumentError for an invalid
// model or one failing the eigenvalue check.
void WriteSedsModel(h5::Group& group, const SedsModel& model);
// Reads and validates. Throws kg::InputError naming the file and group for
// bad data, and refuses (kg::InputError) a model failing the eigenvalue check
// or marked unverified unless require_certified is false (only the verifier
// and the evaluation tools read such models).
SedsModel ReadSedsModel(const h5::Group& group, bool require_certified = true);

}  // namespace kg
