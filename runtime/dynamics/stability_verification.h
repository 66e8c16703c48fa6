#pragma once
// Verifies that a learned SEDS or LPV-DS model is globally asymptotically
// stable at its target, with four checks (P = I for SEDS, the model's
// Lyapunov matrix for LPV-DS):
//   (a) every A_k^T P + P A_k has its largest eigenvalue below -margin;
//   (b) f(x*) = 0;
//   (c) the Lyapunov derivative 2 (x - x*)^T P f(x) < 0 on a dense grid and on
//       random points of a box `range_factor` times the data range, and on
//       random points close to x* (where the sign is decided by tiny values);
//   (d) rollouts from the demo starts and from random starts in the data box
//       converge to x*.
// (a) alone implies global asymptotic stability (V = (x - x*)^T P (x - x*)
// gives Vdot <= -margin |x - x*|^2); (b)-(d) test the evaluated model as
// shipped.
// A CDS model is verified part by part (its master and its slave SEDS) and as
// the coupled system: (e) closed-loop CDS rollouts from every demo start and
// from random starts in a box around them reach the grasp point within
// max_time.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/dynamics/cds_model.h"
#include "runtime/dynamics/seds_model.h"

namespace kg {

struct VerificationOptions {
  int grid_points = 40000;     // dense grid of check (c): about this many points in all
  int random_points = 20000;   // random points of check (c), uniform in the box
  int near_points = 2000;      // random points within 1e-6 .. 1 x the data range of x*
  double range_factor = 10.0;  // the box of check (c): the data box scaled about its centre
  int random_starts = 20;      // random rollout starts of check (d), in the data box x 1.5
  double dt = 0.0;             // s, rollout step; 0: min(0.01, 0.1 / max_k |A_k|_2)
  double max_time = 100.0;     // s, rollout time limit
  double tolerance = 0.0;      // model units, convergence radius; 0: 1e-3 x the data range
  std::uint64_t seed = 1;      // random points and starts

  bool IsValid(std::string* error) const;
};

struct VerificationCheck {
  std::string id;    // "a", "b", "c" or "d"
  std::string name;  // one line: what was checked
  bool passed = false;
  std::string detail;  // the figures behind the verdict
};

struct VerificationReport {
  std::vector<VerificationCheck> checks;  // (a), (b), (c), (d) in this order
  double max_eigenvalue = 0;              // 1/s, max over k of eigmax(A_k^T P + P A_k)
  double worst_lyapunov = 0;  // 1/s, max over checked x of (x-x*)^T P f(x) / (x-x*)^T P (x-x*)
  int lyapunov_points = 0;    // points checked in (c)
  int rollouts = 0;           // rollouts run in (d)
  int rollouts_converged = 0;
  double max_final_distance = 0;  // model units, worst rollout end point

  bool passed() const;
  // Multi-line human-readable report, one line per check.
  std::string Text() const;
};

// Throws kg::ArgumentError for invalid options or an invalid model (a model
// failing (a) is reported, not thrown).
VerificationReport VerifyStability(const SedsModel& model, const VerificationOptions& options);

// The verification of both learned systems of a CDS model (cds_model.h) and
// of the coupled system they make.
struct CdsVerificationReport {
  VerificationReport master;          // the master f_T over xi_T (2-D, m, grasp frame)
  VerificationReport slave;           // the slave f_A over xi_A (1-D, m, grasp frame)
  VerificationReport coupled;         // check (e): closed-loop CDS rollouts, m, grasp frame
  double slowest_convergence = 0;     // s, the slowest converged coupled rollout
  double max_approach_angle_deg = 0;  // worst angle to z_G over the last 5 cm of those rollouts

  bool passed() const { return master.passed() && slave.passed() && coupled.passed(); }
  // The first part that failed, "master", "slave", "coupled"; "" when all passed.
  std::string failed_part() const;
  // The report of the part named "master", "slave" or "coupled". Throws
  // kg::ArgumentError for any other name.
  const VerificationReport& part(const std::string& name) const;
  // The three reports, each under a "<part> verification:" line.
  std::string Text() const;
};

// Verifies model.master, then model.slave, each with `options`, then the
// coupled system: CDS rollouts (controller defaults, dt 1 ms) from the demo
// starts and options.random_starts random starts in their box grown by 10 %
// of its size each way, converged when within options.tolerance (0: 1e-3 x
// the data range) of the grasp point within options.max_time. Throws
// kg::ArgumentError as VerifyStability does (a part failing (a) is
// reported, not thrown).
CdsVerificationReport VerifyCds(const CdsModel& model, const VerificationOptions& options);

}  // namespace kg
