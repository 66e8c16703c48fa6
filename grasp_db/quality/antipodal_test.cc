#include "grasp_db/quality/antipodal_test.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

double AntipodalTest::quality() const {
  if (!(cone > 0.0)) return 0.0;
  return std::clamp(1.0 - std::max(angle_a, angle_b) / cone, 0.0, 1.0);
}

AntipodalTest TestAntipodal(const ContactPair& c, double friction) {
  KG_CHECK_ARG(friction > 0.0 && std::isfinite(friction), "friction must be positive, got ", friction);
  AntipodalTest t;
  t.cone = std::atan(friction);
  const Eigen::Vector3d line = c.b.p_O - c.a.p_O;
  if (line.norm() < 1e-9) return t;
  t.angle_a = AngleBetween(line, -c.a.n_O);
  t.angle_b = AngleBetween(-line, -c.b.n_O);
  t.force_closure = t.angle_a < t.cone && t.angle_b < t.cone;
  return t;
}

}  // namespace kg
