#include "runtime/dynamics/stability_verification.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "runtime/common/error.h"
#include "runtime/dynamics/cds_controller.h"
#include "runtime/dynamics/ds_rollout.h"
#include "runtime/dynamics/seds_ds.h"

namespace kg {

bool VerificationOptions::IsValid(std::string* error) const {
  std::string why;
  if (grid_points < 1 || random_points < 0 || near_points < 0 || random_starts < 0) {
    why = "point counts must be >= 0 (grid_points >= 1)";
  } else if (!(range_factor >= 1)) {
    why = "range_factor must be >= 1";
  } else if (dt < 0 || max_time < 0 || tolerance < 0) {
    why = "dt, max_time and tolerance must be >= 0";
  } else if (dt > 0 && max_time < dt) {
    why = "max_time must be >= dt";
  }
  if (error) *error = why;
  return why.empty();
}

bool VerificationReport::passed() const {
  if (checks.empty()) return false;
  for (const auto& c : checks) {
    if (!c.passed) return false;
  }
  return true;
}

std::string VerificationReport::Text() const {
  std::ostringstream out;
  for (const auto& c : checks) {
    out << "(" << c.id << ") " << (c.passed ? "PASS" : "FAIL") << "  " << c.name << "\n"
        << "      " << c.detail << "\n";
  }
  out << (passed() ? "verdict: stable (all checks passed)" : "verdict: NOT VERIFIED") << "\n";
  return out.str();
}

namespace {

VerificationCheck MakeCheck(std::string id, std::string name) {
  VerificationCheck c;
  c.id = std::move(id);
  c.name = std::move(name);
  return c;
}

std::string Fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

VerificationReport VerifyStability(const SedsModel& model, const VerificationOptions& options) {
  std::string error;
  KG_CHECK_ARG(options.IsValid(&error), "options: ", error);
  const SedsDs ds(model, /*require_certified=*/false);
  const int D = model.dim();
  const int K = model.num_components();
  const Eigen::VectorXd& target = model.target;
  const Eigen::MatrixXd P = model.LyapunovMatrix();
  const bool identity = P.isIdentity(0);
  VerificationReport report;

  // (a) eigenvalues of the symmetric parts.
  {
    VerificationCheck c =
        MakeCheck("a", identity ? "every A_k + A_k^T has its largest eigenvalue below -margin"
                                : "every A_k^T P + P A_k has its largest eigenvalue below -margin");
    int worst_k = 0;
    report.max_eigenvalue = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < K; ++k) {
      const double lambda = MaxLyapunovEigenvalue(model.A[k], P);
      if (lambda > report.max_eigenvalue) {
        report.max_eigenvalue = lambda;
        worst_k = k;
      }
    }
    c.passed = report.max_eigenvalue < -model.margin;
    c.detail = "max eigenvalue " + Fmt(report.max_eigenvalue) + " 1/s (component " +
               std::to_string(worst_k) + ", K = " + std::to_string(K) + "), margin " +
               Fmt(model.margin) + " 1/s";
    report.checks.push_back(c);
  }

  // Scales: the box holding the data and the target.
  Eigen::VectorXd lo = model.data_min.cwiseMin(target);
  Eigen::VectorXd hi = model.data_max.cwiseMax(target);
  const double extent = std::max((hi - lo).maxCoeff(), 1e-12);
  Eigen::VectorXd half = (0.5 * (hi - lo)).cwiseMax(0.05 * extent);
  const Eigen::VectorXd centre = 0.5 * (lo + hi);
  double max_gain = 0;
  for (const auto& A : model.A) {
    max_gain = std::max(max_gain, Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues()(0));
  }

  // (b) f(x*) = 0.
  {
    VerificationCheck c = MakeCheck("b", "f(x*) = 0");
    const Eigen::VectorXd f = ds.Velocity(target);
    const double bound = 1e-12 * std::max(1.0, max_gain * extent);
    c.passed = f.norm() <= bound;
    c.detail = "|f(x*)| = " + Fmt(f.norm()) + " (bound " + Fmt(bound) + ")";
    report.checks.push_back(c);
  }

  // (c) Lyapunov derivative on a grid, random points and points near x*.
  {
    std::mt19937_64 rng(options.seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const Eigen::VectorXd big_half = options.range_factor * half;
    double worst = -std::numeric_limits<double>::infinity();
    int violations = 0;
    int points = 0;
    Eigen::VectorXd x(D), f(D);
    auto check = [&](const Eigen::VectorXd& p) {
      const Eigen::VectorXd e = p - target;
      const Eigen::VectorXd Pe = P * e;
      const double e2 = e.dot(Pe);
      if (!(e2 > 0)) return;
      ds.Velocity(p.data(), f.data());
      const double vdot = 2.0 * Pe.dot(f);
      worst = std::max(worst, Pe.dot(f) / e2);
      if (!(vdot < 0)) ++violations;
      ++points;
    };
    const int per_axis =
        std::max(3, static_cast<int>(std::floor(std::pow(options.grid_points, 1.0 / D) + 1e-9)));
    std::vector<int> idx(D, 0);
    for (bool done = false; !done;) {
      for (int i = 0; i < D; ++i) {
        x(i) = centre(i) + big_half(i) * (-1.0 + 2.0 * idx[i] / (per_axis - 1));
      }
      check(x);
      int i = 0;
      while (i < D && ++idx[i] == per_axis) idx[i++] = 0;
      done = i == D;
    }
    for (int n = 0; n < options.random_points; ++n) {
      for (int i = 0; i < D; ++i) x(i) = centre(i) + big_half(i) * unit(rng);
      check(x);
    }
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> log_radius(std::log(1e-6), 0.0);
    for (int n = 0; n < options.near_points; ++n) {
      Eigen::VectorXd dir(D);
      for (int i = 0; i < D; ++i) dir(i) = normal(rng);
      x = target + dir.normalized() * extent * std::exp(log_radius(rng));
      check(x);
    }
    report.worst_lyapunov = worst;
    report.lyapunov_points = points;
    const std::string Pname = identity ? "" : " P";
    VerificationCheck c =
        MakeCheck("c", "2 (x-x*)^T" + Pname + " f(x) < 0 on a grid and random points out to " +
                           Fmt(options.range_factor) + "x the data range");
    c.passed = violations == 0 && points > 0;
    c.detail = std::to_string(points) + " points (" + std::to_string(per_axis) + "^" +
               std::to_string(D) + " grid), " + std::to_string(violations) +
               " violations, max (x-x*)^T" + Pname + " f / (x-x*)^T" + Pname +
               " (x-x*) = " + Fmt(worst) + " 1/s";
    report.checks.push_back(c);
  }

  // (d) rollouts from demo starts and random starts.
  {
    RolloutOptions ro;
    ro.dt = options.dt > 0 ? options.dt : std::min(0.01, 0.1 / std::max(max_gain, 1e-12));
    ro.max_time = std::max(options.max_time, ro.dt);
    ro.tolerance = options.tolerance > 0 ? options.tolerance : 1e-3 * extent;
    ro.record_every = 1 << 30;
    std::vector<Eigen::VectorXd> starts;
    for (int m = 0; m < model.demo_starts.cols(); ++m)
      starts.emplace_back(model.demo_starts.col(m));
    std::mt19937_64 rng(options.seed + 1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int n = 0; n < options.random_starts; ++n) {
      Eigen::VectorXd x(D);
      for (int i = 0; i < D; ++i) x(i) = centre(i) + 1.5 * half(i) * unit(rng);
      starts.push_back(x);
    }
    double worst_time = 0;
    for (const auto& x0 : starts) {
      const Rollout r = RolloutDs(ds, x0, ro);
      ++report.rollouts;
      if (r.converged) {
        ++report.rollouts_converged;
        worst_time = std::max(worst_time, r.duration);
      }
      report.max_final_distance =
          std::max(report.max_final_distance, std::isfinite(r.final_distance)
                                                  ? r.final_distance
                                                  : std::numeric_limits<double>::infinity());
    }
    VerificationCheck c =
        MakeCheck("d", "rollouts from the demo starts and random starts converge");
    c.passed = report.rollouts_converged == report.rollouts;
    c.detail = std::to_string(report.rollouts_converged) + "/" + std::to_string(report.rollouts) +
               " converged to |x-x*| < " + Fmt(ro.tolerance) + " within " + Fmt(ro.max_time) +
               " s (dt " + Fmt(ro.dt) + " s, slowest " + Fmt(worst_time) +
               " s), worst final distance " + Fmt(report.max_final_distance);
    report.checks.push_back(c);
  }
  return report;
}

std::string CdsVerificationReport::failed_part() const {
  if (!master.passed()) return "master";
  if (!slave.passed()) return "slave";
  if (!coupled.passed()) return "coupled";
  return "";
}

const VerificationReport& CdsVerificationReport::part(const std::string& name) const {
  if (name == "master") return master;
  if (name == "slave") return slave;
  KG_CHECK_ARG(name == "coupled", "part must be \"master\", \"slave\" or \"coupled\", got \"", name,
               "\"");
  return coupled;
}

std::string CdsVerificationReport::Text() const {
  return "master verification:\n" + master.Text() + "slave verification:\n" + slave.Text() +
         "coupled verification:\n" + coupled.Text();
}

CdsVerificationReport VerifyCds(const CdsModel& model, const VerificationOptions& options) {
  CdsVerificationReport report;
  report.master = VerifyStability(model.master, options);
  report.slave = VerifyStability(model.slave, options);
  const int M = static_cast<int>(model.master.demo_starts.cols());
  std::vector<Eigen::Vector3d> starts;
  for (int m = 0; m < M && m < model.slave.demo_starts.cols(); ++m) {
    starts.emplace_back(model.master.demo_starts(0, m), model.master.demo_starts(1, m),
                        model.slave.demo_starts(0, m));
  }
  Eigen::Vector3d lo(model.master.data_min(0), model.master.data_min(1), model.slave.data_min(0));
  Eigen::Vector3d hi(model.master.data_max(0), model.master.data_max(1), model.slave.data_max(0));
  const double range = (hi - lo).norm();
  Eigen::Vector3d slo = lo, shi = hi;
  if (!starts.empty()) {
    slo = shi = starts.front();
    for (const auto& p : starts) {
      slo = slo.cwiseMin(p);
      shi = shi.cwiseMax(p);
    }
  }
  const Eigen::Vector3d grow = 0.1 * (shi - slo).cwiseMax(Eigen::Vector3d::Constant(0.01 * range));
  slo -= grow;
  shi += grow;
  std::mt19937_64 rng(options.seed + 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n = 0; n < options.random_starts; ++n) {
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) p(i) = slo(i) + (shi(i) - slo(i)) * unit(rng);
    starts.push_back(p);
  }
  CdsRolloutOptions ro;
  ro.tolerance = options.tolerance > 0 ? options.tolerance : 1e-3 * std::max(range, 1e-12);
  ro.max_time = options.max_time > 0 ? options.max_time : 30.0;
  ro.record_every = 1 << 20;
  VerificationReport& c = report.coupled;
  VerificationCheck check = MakeCheck(
      "e", "coupled CDS rollouts from the demo starts and a box around them reach the grasp point");
  if (!report.master.passed() || !report.slave.passed()) {
    check.detail = "not run: the " + report.failed_part() + " failed its verification";
    c.checks.push_back(check);
    return report;
  }
  const CdsController controller(model);
  for (const auto& p0 : starts) {
    const CdsRollout r = RolloutCds(controller, p0, Eigen::Quaterniond::Identity(), ro);
    ++c.rollouts;
    if (r.converged) {
      ++c.rollouts_converged;
      report.slowest_convergence = std::max(report.slowest_convergence, r.duration);
      report.max_approach_angle_deg =
          std::max(report.max_approach_angle_deg, r.max_approach_angle_deg);
    }
    c.max_final_distance =
        std::max(c.max_final_distance, std::isfinite(r.final_distance)
                                           ? r.final_distance
                                           : std::numeric_limits<double>::infinity());
  }
  check.passed = c.rollouts > 0 && c.rollouts_converged == c.rollouts;
  check.detail = std::to_string(c.rollouts_converged) + "/" + std::to_string(c.rollouts) +
                 " within " + Fmt(ro.tolerance) + " m in " + Fmt(ro.max_time) + " s (slowest " +
                 Fmt(report.slowest_convergence) + " s, worst approach angle " +
                 Fmt(report.max_approach_angle_deg) + " deg), worst final distance " +
                 Fmt(c.max_final_distance) + " m";
  c.checks.push_back(check);
  return report;
}

}  // namespace kg
