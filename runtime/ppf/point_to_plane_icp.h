#pragma once
// Point-to-plane ICP (Chen & Medioni) of scene points against a model's
// dense surflets, Gauss-Newton on SE(3) with Eigen (the runtime does not use
// Ceres). Correspondences: nearest model point with a compatible normal
// within a shrinking distance (kept above the residuals' noise); residuals weighted by Tukey's
// biweight.

#include <Eigen/Core>
#include <string>

#include "runtime/geometry/pose.h"
#include "runtime/ppf/ppf_model.h"

namespace kg {

struct IcpOptions {
  int max_iterations = 12;
  double initial_distance =
      0.0;  // metres: correspondence gate at the first iteration (Detector: 0.1 x diameter)
  double final_distance =
      0.0;  // metres: the gate shrinks geometrically to this (Detector: 0.02 x diameter)
  double noise_gate_sigmas = 3.0;  // and never below this x the last iteration's residual RMS
                                   // (0: the schedule alone)
  double min_normal_cos = 0.5;     // cosine between scene and model normals for a correspondence
  double min_step = 1e-5;          // stop when the update (rad + metres) is below this
  int min_correspondences = 12;    // fewer: stop and report failure
  bool IsValid(std::string* error) const;
};

struct IcpResult {
  Pose X_SO;  // refined object pose in the scene frame
  int iterations = 0;
  int correspondences = 0;  // at the last iteration
  double rmse = 0;          // metres, point-to-plane, at the last iteration
  bool converged = false;   // the update fell below min_step
  bool failed = false;      // too few correspondences; X_SO is the initial pose
};

// Refines X_SO from scene points p_S with normals n_S ((3 x P) each, frame
// S). Allocates nothing. Tukey's scale is the current correspondence gate.
IcpResult RefinePose(const PpfModel& model, const Eigen::Matrix3Xf& p_S,
                     const Eigen::Matrix3Xf& n_S, const Pose& X_SO, const IcpOptions& options);

}  // namespace kg
