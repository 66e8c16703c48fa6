#pragma once
// The simulated WSG 50 of a SimWorld: implements kg::Gripper. Each finger is
// a slide joint driven by a motor. A travel reference moves towards the
// commanded width at the finger speed; a PD controller on the finger's
// travel error computes its force, clamped to the commanded force limit, so
// fingers that meet an object stop and press it with that force (the
// reference runs on, the error grows, the force saturates).

#include "runtime/grasp/wsg50_geometry.h"
#include "runtime/hardware/gripper.h"

struct mjModel_;
struct mjData_;

namespace kg {

struct SimGripperGains {
  double kp = 4000.0;   // N/m on the travel error
  double kd = 40.0;     // N s/m on the travel speed
  double speed = 0.1;   // m/s of each finger's travel reference (the WSG 50 allows 0.42)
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
  // Both fingers stopped (< 5 mm/s) short of the commanded width (by more
  // than 1 mm), each pressing at its force limit, and the fingers not closed
  // on each other (width > 1 mm).
  bool holding() const override;
  double max_width() const override { return geometry_.max_opening; }

  double target_width() const { return target_width_; }
  double force_limit() const { return force_limit_; }
  // Inward travel (m) and its rate (m/s) of finger f.
  double travel(Finger f) const;
  double travel_rate(Finger f) const;

  // Places both fingers at `width` with zero velocity and commands it.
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
  double reference_[2] = {0.0, 0.0};  // travel references, m
  double force_[2] = {0.0, 0.0};  // last commanded finger forces, N (positive closes)
};

}  // namespace kg
