#pragma once
// The simulated WSG 50 of a SimWorld: implements kg::Gripper. Each finger is
// a slide joint driven by a motor. A travel reference moves towards the
// commanded width at the finger speed; a PD controller on the finger's
// travel error computes its force, clamped to the commanded force limit.
// Like the WSG 50's grip command, a finger that an object stops while the
// width is short of its target (the reference has arrived, the finger stands
// still, the width more than 1 mm short) switches to pressing: it pushes
// with the full force limit (damped), however thin the object is. The
// fingers go back to position control when the width reaches its target
// (the object is gone) or on the next Move.

#include "runtime/grasp/wsg50_geometry.h"
#include "runtime/hardware/gripper.h"

struct mjModel_;
struct mjData_;

namespace kg {

struct SimGripperGains {
  double kp = 4000.0;  // N/m on the travel error
  double kd = 40.0;    // N s/m on the travel speed
  double speed = 0.1;  // m/s of each finger's travel reference (the WSG 50 allows 0.42)
};

class SimGripper : public Gripper {
 public:
  // Binds to the finger joints and motors WorldMjcf generated. Throws
  // kg::ArgumentError when an element is missing. Starts fully open with
  // the datasheet force limit.
  SimGripper(const mjModel_* m, mjData_* d, const Wsg50Geometry& geometry, SimGripperGains gains);

  // Throws kg::ArgumentError for a width outside [0, max_width()] or a force
  // limit outside (0, geometry.max_force].
  void Move(double width, double force_limit) override;
  double width() const override;
  // What the WSG 50 reports as holding a part: the width stopped (changing
  // by < 5 mm/s, low-passed over 50 ms) short of the commanded width by more than 1 mm, a finger
  // stopped by the object and pressing it at the commanded force limit, and
  // the fingers not closed on each other (width > 1 mm). The other finger
  // may be pressing too or stand at its target: the fingers move
  // independently (the arm does not yield as the DB's closing model assumes,
  // so an off-centre object meets one finger at its target).
  bool holding() const override;
  // The larger of the two fingers' commanded forces, N.
  double force() const override;
  // Fault injection: the fingers' force is capped at `force_cap` newtons
  // (below the commanded limit: a weakened grip) until the next Move.
  void WeakenGrip(double force_cap);
  // Finger f is stopped by an object and pressing at the force limit.
  bool pressing(Finger f) const { return pressing_[static_cast<int>(f)]; }
  double max_width() const override { return geometry_.max_opening; }

  double target_width() const { return target_width_; }
  double force_limit() const { return force_limit_; }
  // Inward travel (m) and its rate (m/s) of finger f.
  double travel(Finger f) const;
  double travel_rate(Finger f) const;

  // Places both fingers at `width` with zero velocity and commands it.
  // Also ends pressing.
  void Reset(double width);
  // Called by SimWorld between mj_step1 and mj_step2: PD forces, clamped,
  // plus compensation of the fingers' gravity and bias forces.
  void ApplyControl();

 private:
  const mjModel_* m_;
  mjData_* d_;
  Wsg50Geometry geometry_;
  SimGripperGains gains_;
  int qpos_[2];
  int dof_[2];
  int actuator_[2];
  double target_width_;
  double force_limit_;
  double reference_[2] = {0.0, 0.0};   // travel references, m
  double force_[2] = {0.0, 0.0};       // last commanded finger forces, N (positive closes)
  bool pressing_[2] = {false, false};  // stopped by an object, pushing at the force limit
  double width_rate_ = 0.0;            // m/s, low-passed rate of the width
  double force_cap_ = -1.0;            // N, < 0: none (WeakenGrip)
};

}  // namespace kg
