#include "runtime/grasp/lift_rule.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

bool LiftRule::IsValid(std::string* error) const {
  if (std::isfinite(min_height) && min_height > 0.0 && std::isfinite(swing_clearance) &&
      swing_clearance >= 0.0) {
    return true;
  }
  if (error) *error = "lift min_height must be positive and swing_clearance not negative";
  return false;
}

double SwingRadius(const CollisionGeometry& geometry, const Eigen::Vector3d& p_O) {
  const Eigen::Matrix3Xd& v = geometry.mesh.vertices;
  KG_CHECK_ARG(v.cols() > 0, "SwingRadius: the object's mesh has no vertices");
  return std::sqrt((v.colwise() - p_O).colwise().squaredNorm().maxCoeff());
}

double LiftHeight(const LiftRule& rule, double swing_radius, double height) {
  return std::max(rule.min_height, swing_radius - height + rule.swing_clearance);
}

}  // namespace kg
