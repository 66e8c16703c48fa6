#include "runtime/arm/kuka_lwr4.h"

#include <cmath>

namespace kg {
namespace {
constexpr double kDeg = M_PI / 180.0;
}  // namespace

ArmModel KukaLwr4(const Pose& X_FT) {
  ArmModel m;
  m.name = "kuka_lwr4";
  m.dh = {{{0.0, M_PI / 2, 0.3105, 0.0},
           {0.0, -M_PI / 2, 0.0, 0.0},
           {0.0, -M_PI / 2, 0.4, 0.0},
           {0.0, M_PI / 2, 0.0, 0.0},
           {0.0, M_PI / 2, 0.39, 0.0},
           {0.0, -M_PI / 2, 0.0, 0.0},
           {0.0, 0.0, 0.078, 0.0}}};
  const JointVector range = (JointVector() << 170, 120, 170, 120, 170, 120, 170).finished() * kDeg;
  m.limits.lower = -range;
  m.limits.upper = range;
  m.limits.max_velocity = (JointVector() << 110, 110, 128, 128, 204, 184, 184).finished() * kDeg;
  m.home = (JointVector() << 0, -25, 0, 80, 0, -75, 0).finished() * kDeg;
  m.X_FT = X_FT;
  return m;
}

}  // namespace kg
