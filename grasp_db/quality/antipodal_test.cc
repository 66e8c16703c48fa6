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
  KG_CHECK_ARG(friction > 0.0 && std::isfinite(friction), "friction must be positive, got ",
               friction);
  AntipodalTest t;
  t.cone = std::atan(friction);
  t.angle_a = AngleBetween(c.squeeze_O, -c.a.n_O);
  t.angle_b = AngleBetween(-c.squeeze_O, -c.b.n_O);
  t.force_closure = t.angle_a < t.cone && t.angle_b < t.cone;
  return t;
}

}  // namespace kg
