#pragma once
// Synthetic human-like reach-to-grasp demonstrations in the grasp frame G
// (grasp point at the origin, the gripper approaching from negative z_G).
// Each demo:
//   - a minimum-jerk progress s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 over a
//     duration T, so the speed profile is bell-shaped;
//   - approach coordinate z = z0 (1 - s), z0 < 0;
//   - tangent coordinates (x, y) = R(curl u) l0 (1 - u)^3 with u = min(s / s_T, 1):
//     a curved path (the lateral offset l0 turns by `curl` rad while it shrinks)
//     that reaches the approach axis at progress s_T < 1, so the last part of
//     every demo is a straight approach along z_G;
//   - Gaussian position noise whose standard deviation scales with the
//     distance still to go (signal-dependent motor noise), zero at the grasp.
// Velocities are the exact derivatives of the noise-free path.

#include <cstdint>
#include <random>
#include <string>

#include "learn/demos_io/demo_set.h"

namespace kg {

struct ReachDemoOptions {
  int num_demos = 8;              // >= 1
  double rate_hz = 100;           // sample rate (> 0)
  double duration_min = 1.2;      // s, T drawn uniformly in [min, max]
  double duration_max = 1.8;      // s
  double approach_min = 0.25;     // m, |z0| drawn uniformly in [min, max]
  double approach_max = 0.40;     // m
  double lateral_min = 0.08;      // m, |l0| drawn uniformly in [min, max], direction uniform
  double lateral_max = 0.25;      // m
  double max_curl = 0.8;          // rad, curl drawn uniformly in [-max, max]
  double tangent_end_min = 0.55;  // s_T drawn uniformly in [min, max], in (0, 1)
  double tangent_end_max = 0.70;
  double noise = 0.01;  // noise standard deviation, x the distance still to go

  bool IsValid(std::string* error) const;
};

// Demos with positions (x, y, z) in m in frame G and velocities in m/s.
// Throws kg::ArgumentError for invalid options.
DemoSet GenerateReachDemos(const ReachDemoOptions& options, std::mt19937& rng);

}  // namespace kg
