#pragma once
// The CDS controller, Algorithm 1 of Shukla & Billard (2012), in the grasp
// frame G (origin at the grasp point, approach axis z_G, the gripper coming
// from negative z_G). Per step, from the measured end-effector position
// p_GE = (xi_T, xi_A):
//   xidot_T = f_T(xi_T);            xi_T' = xi_T + xidot_T dt
//   xi_A~   = E[xi_A | |xi_T'|] - E[xi_A | 0]
//   xidot_A = alpha f_A(beta (xi_A - xi_A~));   xi_A' = xi_A + xidot_A dt
// The state is re-read every step (a push is answered without re-planning)
// and Step() never allocates.
//
// Orientation: slerp coupled to progress. From the start orientation R_GE0
// to the goal R_GE = I (gripper z along z_G), with progress
//   s = clamp((d0 - d) / (d0 - align_distance), 0, 1),  d = |p_GE|,
// so the gripper is aligned with the approach axis whenever it is within
// align_distance of the grasp point (and from the start if d0 <= align_distance).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "runtime/dynamics/cds_model.h"
#include "runtime/dynamics/seds_ds.h"
#include "runtime/dynamics/small_types.h"

namespace kg {

struct CdsControllerOptions {
  double alpha = 0;              // slave speed factor; 0: the model's alpha
  double beta = 0;               // coupling gain; 0: the model's beta
  double dt = 0.001;             // s, control period (> 0)
  double align_distance = 0.05;  // m, the orientation is at the goal within this distance (> 0)

  bool IsValid(std::string* error) const;
};

// What a reach remembers from its start (for the orientation schedule).
struct CdsReach {
  double start_distance = 0;                                  // m, |p_GE| at the start
  Eigen::Quaterniond q_GE0 = Eigen::Quaterniond::Identity();  // start orientation of E in G
};

struct CdsCommand {
  Eigen::Vector3d v_GE = Eigen::Vector3d::Zero();            // m/s desired velocity, frame G
  Eigen::Vector3d p_GE_next = Eigen::Vector3d::Zero();       // m desired next position, frame G
  Eigen::Quaterniond q_GE = Eigen::Quaterniond::Identity();  // desired orientation of E in G
  double progress = 0;  // s in [0, 1] of the orientation schedule
};

class CdsController {
 public:
  // Throws kg::ArgumentError for an invalid model or options, or a model
  // beyond the runtime's fixed capacity.
  explicit CdsController(CdsModel model, const CdsControllerOptions& options = {});

  const CdsModel& model() const { return model_; }
  double alpha() const { return alpha_; }
  double beta() const { return beta_; }
  double dt() const { return options_.dt; }

  // Starts a reach from p_GE0 (m, frame G) with orientation q_GE0.
  CdsReach Begin(const Eigen::Vector3d& p_GE0, const Eigen::Quaterniond& q_GE0) const;
  // One control step from the measured position p_GE (m, frame G). No allocation.
  CdsCommand Step(const CdsReach& reach, const Eigen::Vector3d& p_GE) const;
  // xi_A~(psi) = E[xi_A | psi] - E[xi_A | 0], m. No allocation.
  double CoupledApproach(double psi) const;

 private:
  double Conditional(double psi) const;

  CdsModel model_;
  CdsControllerOptions options_;
  double alpha_ = 1, beta_ = 1;
  SedsDs master_, slave_;
  // Inference components: log(pi_k / sqrt(S_rr)), mean psi, 1 / S_rr,
  // regression value at psi = 0 and slope S_ar / S_rr.
  ComponentVector log_w_, mean_psi_, inv_var_, offset_, slope_;
  double at_zero_ = 0;  // E[xi_A | 0]
};

struct CdsPush {
  double time = 0;                                   // s after the start
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // m, added to the position, frame G
};

struct CdsRolloutOptions {
  double tolerance = 1e-3;      // m: stop when |p_GE| < tolerance (> 0)
  double max_time = 30.0;       // s (> 0)
  int record_every = 1;         // keep every n-th state (>= 1)
  std::vector<CdsPush> pushes;  // applied once each, at the first step at or after its time

  bool IsValid(std::string* error) const;
};

struct CdsRollout {
  Eigen::MatrixXd positions;     // (3 x N) m, frame G; first the start, last the final state
  Eigen::VectorXd times;         // (N) s
  Eigen::MatrixXd orientations;  // (4 x N) quaternions (w, x, y, z) of E in G
  bool converged = false;
  double final_distance = 0;  // m
  double duration = 0;        // s
  int steps = 0;
  // Largest angle (deg) between the motion direction and z_G over the final
  // approach: the steps after the last entry within `approach_distance` of
  // the grasp point, until the tolerance ball.
  double max_approach_angle_deg = 0;
};

// Runs the controller in closed loop on a kinematic end effector (the
// commanded next position becomes the measured one), with optional pushes.
CdsRollout RolloutCds(const CdsController& controller, const Eigen::Vector3d& p_GE0,
                      const Eigen::Quaterniond& q_GE0, const CdsRolloutOptions& options,
                      double approach_distance = 0.05);

}  // namespace kg
