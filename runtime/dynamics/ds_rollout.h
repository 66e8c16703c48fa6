#pragma once
// Integrates a learned dynamical system from a start point with explicit
// Euler at a fixed step until |x - x*| < tolerance or a time limit.

#include <Eigen/Core>
#include <string>

#include "runtime/dynamics/seds_ds.h"

namespace kg {

struct RolloutOptions {
  double dt = 0.01;         // s, integration step (> 0)
  double tolerance = 1e-3;  // model units: stop when |x - x*| < tolerance (> 0)
  double max_time = 60.0;   // s, give up after this long (>= dt)
  int record_every = 1;     // keep every n-th state in the trajectory (>= 1)

  bool IsValid(std::string* error) const;
};

struct Rollout {
  Eigen::MatrixXd positions;  // (D x N) recorded states, the first is x0, the last the final state
  bool converged = false;     // reached |x - x*| < tolerance within max_time
  double final_distance = 0;  // |x - x*| at the end, model units
  double duration = 0;        // s of simulated time
  int steps = 0;              // Euler steps taken
};

// x0: (D) start, model frame. Throws kg::ArgumentError for bad options or size.
Rollout RolloutDs(const SedsDs& ds, const Eigen::VectorXd& x0, const RolloutOptions& options);

}  // namespace kg
