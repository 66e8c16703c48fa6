#include "runtime/dynamics/ds_rollout.h"

#include <cmath>
#include <vector>

#include "runtime/common/error.h"

namespace kg {

bool RolloutOptions::IsValid(std::string* error) const {
  std::string why;
  if (!(dt > 0))
    why = "dt must be > 0";
  else if (!(tolerance > 0))
    why = "tolerance must be > 0";
  else if (!(max_time >= dt))
    why = "max_time must be >= dt";
  else if (record_every < 1)
    why = "record_every must be >= 1";
  if (error) *error = why;
  return why.empty();
}

Rollout RolloutDs(const SedsDs& ds, const Eigen::VectorXd& x0, const RolloutOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  const int D = ds.dim();
  KG_CHECK_ARG(x0.size() == D, "x0 has size ", x0.size(), ", expected ", D);
  KG_CHECK_ARG(x0.allFinite(), "x0 is not finite");
  const Eigen::VectorXd& target = ds.model().target;
  const int max_steps = static_cast<int>(std::ceil(options.max_time / options.dt - 1e-9));
  std::vector<double> recorded(x0.data(), x0.data() + D);
  Eigen::VectorXd x = x0;
  Eigen::VectorXd xdot(D);
  Rollout r;
  double distance = (x - target).norm();
  while (distance >= options.tolerance && std::isfinite(distance) && r.steps < max_steps) {
    ds.Velocity(x.data(), xdot.data());
    x += options.dt * xdot;
    ++r.steps;
    distance = (x - target).norm();
    if (r.steps % options.record_every == 0)
      recorded.insert(recorded.end(), x.data(), x.data() + D);
  }
  if (r.steps % options.record_every != 0) recorded.insert(recorded.end(), x.data(), x.data() + D);
  r.positions = Eigen::Map<const Eigen::MatrixXd>(recorded.data(), D, recorded.size() / D);
  r.converged = distance < options.tolerance;
  r.final_distance = distance;
  r.duration = r.steps * options.dt;
  return r;
}

}  // namespace kg
