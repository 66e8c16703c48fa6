#include "runtime/arm/arm_model.h"

#include <cmath>

namespace kg {

bool ArmModel::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  for (int i = 0; i < kArmDof; ++i) {
    const std::string j = "joint " + std::to_string(i + 1);
    if (!std::isfinite(limits.lower[i]) || !std::isfinite(limits.upper[i]))
      return fail(j + ": limits not finite");
    if (!(limits.lower[i] < limits.upper[i]))
      return fail(j + ": lower limit not below upper limit");
    if (!(limits.max_velocity[i] > 0.0)) return fail(j + ": max velocity not positive");
    if (home[i] < limits.lower[i] || home[i] > limits.upper[i])
      return fail(j + ": home outside the limits");
    const DhRow& r = dh[i];
    if (!std::isfinite(r.a) || !std::isfinite(r.alpha) || !std::isfinite(r.d) ||
        !std::isfinite(r.theta_offset))
      return fail(j + ": DH parameters not finite");
  }
  const Eigen::Matrix3d R = X_FT.linear();
  if (!X_FT.matrix().allFinite() ||
      (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-9 || R.determinant() < 0.0)
    return fail("X_FT is not a rigid transform");
  return true;
}

Pose DhTransform(const DhRow& row, double q) {
  Pose X = Pose::Identity();
  X.rotate(Eigen::AngleAxisd(row.theta_offset + q, Eigen::Vector3d::UnitZ()));
  X.translate(Eigen::Vector3d(row.a, 0.0, row.d));
  X.rotate(Eigen::AngleAxisd(row.alpha, Eigen::Vector3d::UnitX()));
  return X;
}

}  // namespace kg
