#pragma once
// Evaluates a SEDS model, xdot = sum_k h_k(x) A_k (x - x*). Immutable after
// construction (thread-safe to share); Velocity() never allocates, so it can
// run inside a control loop. f(x*) is exactly 0 by this form.

#include <Eigen/Core>
#include <vector>

#include "runtime/dynamics/gaussian_gating.h"
#include "runtime/dynamics/seds_model.h"
#include "runtime/dynamics/small_types.h"

namespace kg {

class SedsDs {
 public:
  // Throws kg::ArgumentError when the model is invalid, exceeds kMaxDsDim /
  // kMaxDsComponents, or (with require_certified, the default) fails the
  // eigenvalue check (a). Only the verifier evaluates uncertified models.
  explicit SedsDs(SedsModel model, bool require_certified = true);

  const SedsModel& model() const { return model_; }
  int dim() const { return model_.dim(); }

  // x: (D) position, model frame. Writes xdot (D), model units per second.
  void Velocity(const double* x, double* xdot) const;
  // Convenience overload (allocates the result).
  Eigen::VectorXd Velocity(const Eigen::VectorXd& x) const;

 private:
  SedsModel model_;
  GaussianGating gating_;
  std::vector<SmallMatrix> A_;  // K of (D x D)
  SmallVector target_;          // (D)
};

}  // namespace kg
