#include "learn/cds/reach_demo_generator.h"

#include <algorithm>
#include <cmath>

#include "runtime/common/error.h"

namespace kg {

bool ReachDemoOptions::IsValid(std::string* error) const {
  auto fail = [&](const char* what) {
    if (error) *error = what;
    return false;
  };
  if (num_demos < 1) return fail("num_demos must be >= 1");
  if (!(rate_hz > 0)) return fail("rate_hz must be > 0");
  if (!(duration_min > 0 && duration_min <= duration_max)) return fail("0 < duration_min <= max");
  if (!(approach_min > 0 && approach_min <= approach_max)) return fail("0 < approach_min <= max");
  if (!(lateral_min >= 0 && lateral_min <= lateral_max)) return fail("0 <= lateral_min <= max");
  if (!(max_curl >= 0)) return fail("max_curl must be >= 0");
  if (!(tangent_end_min > 0 && tangent_end_min <= tangent_end_max && tangent_end_max < 1)) {
    return fail("0 < tangent_end_min <= tangent_end_max < 1");
  }
  if (!(noise >= 0)) return fail("noise must be >= 0");
  return true;
}

DemoSet GenerateReachDemos(const ReachDemoOptions& o, std::mt19937& rng) {
  std::string error;
  KG_CHECK_ARG(o.IsValid(&error), error);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  std::normal_distribution<double> gauss(0.0, 1.0);
  DemoSet set;
  set.source = "synthetic reach generator";
  set.position_names = {"x", "y", "z"};
  set.velocities_from_file = true;
  for (int d = 0; d < o.num_demos; ++d) {
    const double T = uniform(o.duration_min, o.duration_max);
    const double z0 = -uniform(o.approach_min, o.approach_max);
    const double l = uniform(o.lateral_min, o.lateral_max);
    const double phi = uniform(-M_PI, M_PI);
    const double curl = uniform(-o.max_curl, o.max_curl);
    const double s_t = uniform(o.tangent_end_min, o.tangent_end_max);
    const int n = static_cast<int>(std::round(T * o.rate_hz)) + 1;
    Demo demo;
    demo.id = d + 1;
    demo.t.resize(n);
    demo.x.resize(3, n);
    demo.xdot.resize(3, n);
    for (int i = 0; i < n; ++i) {
      const double tau = static_cast<double>(i) / (n - 1);
      const double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
      const double sdot = 30 * tau * tau * (1 - tau) * (1 - tau) / T;
      const double u = std::min(s / s_t, 1.0);
      const double udot = s < s_t ? sdot / s_t : 0.0;
      const double a = phi + curl * u;
      const double m = l * std::pow(1 - u, 3);
      const double mdot = -3 * l * (1 - u) * (1 - u) * udot;
      const Eigen::Vector3d p(m * std::cos(a), m * std::sin(a), z0 * (1 - s));
      const Eigen::Vector3d v(mdot * std::cos(a) - m * std::sin(a) * curl * udot,
                              mdot * std::sin(a) + m * std::cos(a) * curl * udot, -z0 * sdot);
      const double sd = o.noise * p.norm();
      demo.t(i) = tau * T;
      demo.x.col(i) = p + sd * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      demo.xdot.col(i) = v;
    }
    demo.x.col(n - 1).setZero();
    set.demos.push_back(std::move(demo));
  }
  return set;
}

}  // namespace kg
