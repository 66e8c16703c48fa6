#pragma once
// A SEDS dynamical system (Khansari-Zadeh & Billard 2011), as learned offline
// and evaluated by the runtime:
//   xdot = f(x) = sum_k h_k(x) A_k (x - x*),
// with h_k the posterior weights of a Gaussian mixture over positions and
// every A_k + A_k^T negative definite, so V(x) = |x - x*|^2 decreases along
// every trajectory and x* is globally asymptotically stable.
//
// Bundle group layout (the /seds section, kSedsSection in
// runtime/bundle/bundle_sections.h, and /cds/master, /cds/slave):
//   @kind "seds", @dim, @num_components, @margin (1/s), @objective,
//   @verified (1, or 0 for a model its learner could not verify and wrote only
//   because --allow-unverified was given; absent in older bundles: 1)
//   priors (K), means (K x D), covariances (K*D x D)   the gating mixture
//   A (K*D x D)       rows [k*D, (k+1)*D) hold A_k, 1/s
//   target (D)        x*
//   data_min, data_max (D)   bounding box of the training positions
//   demo_starts (M x D)      first position of every training demo

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/bundle/h5.h"
#include "runtime/dynamics/gaussian_mixture.h"

namespace kg {

struct SedsModel {
  GaussianMixture gating;          // over positions: D dims, K components
  std::vector<Eigen::MatrixXd> A;  // K of (D x D), 1/s
  Eigen::VectorXd target;          // (D) attractor x*, model frame
  double margin = 0;               // 1/s: eigmax(A_k + A_k^T) < -margin for every k
  Eigen::VectorXd data_min;        // (D) lower corner of the training positions
  Eigen::VectorXd data_max;        // (D) upper corner of the training positions
  Eigen::MatrixXd demo_starts;     // (D x M) first positions of the training demos
  std::string objective = "mse";   // how it was fitted: "mse" or "likelihood"
  bool verified = true;            // false: failed its learner's verification (see @verified)

  int dim() const { return gating.dim(); }
  int num_components() const { return gating.num_components(); }
};

// Largest eigenvalue of A + A^T for a square A.
double MaxEigenvalueOfSymmetricPart(const Eigen::MatrixXd& A);

// Structural validity: sizes, finite values, a valid gating mixture,
// margin > 0, data_min <= data_max. Does not test stability.
bool IsValid(const SedsModel& model, std::string* error);

// Check (a) of the verification: every A_k + A_k^T has its largest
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
