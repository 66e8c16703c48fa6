#pragma once
// Settings of the simulated world (MuJoCo): solver, contact, the arm's joint
// servo and the gripper's finger controller. Defaults follow DESIGN.md's
// "Simulated hardware" settings.

#include <string>

#include "runtime/grasp/wsg50_geometry.h"
#include "runtime/hardware/arm.h"

namespace kg {

struct SimWorldOptions {
  double timestep = 0.002;          // s; 1-2 ms keeps finger contacts stable
  double impratio = 10.0;           // frictional-to-normal impedance ratio (elliptic cones)
  double friction = 1.0;            // sliding friction of every geom (pairs take the larger)
  double contact_timeconst = 0.01;  // s, contact stiffness (solref; >= 2 timesteps). With solimp
                                    // 0.95-0.99 a finger pressing at 40 N sinks about 0.4 mm
  double finger_torsional_friction = 0.01;  // m: torsional friction of the finger pads (condim 4)
  // Each finger is a grid of boxes tiling the finger box: MuJoCo makes one
  // contact per geom pair, so a single box touches an object piece at one
  // point and cannot hold a moment about an axis across the closing
  // direction (the bowl's rim pinches pivoted out of the fingers). A grid
  // makes a contact patch. Cells along the finger length (z_G) and across its width
  // (y_G); 2 x 2 lifts the most grasps of the shipped sets (finer grids lose
  // thin-wall pinches on the cells' inner edges).
  int finger_cells_along = 2;
  int finger_cells_across = 2;
  double object_density = 1000.0;  // kg/m^3 of the objects' convex pieces (assumption: about a
                                   // filled can; a ceramic mug's walls are ~2000)
  // Joint servo of the LWR's joint-impedance mode: position gain, joint
  // damping and reflected motor inertia per joint, and torque limits.
  JointVector arm_kp =
      (JointVector() << 3000, 3000, 1500, 1500, 800, 400, 400).finished();               // Nm/rad
  JointVector arm_damping = (JointVector() << 150, 150, 60, 60, 25, 13, 13).finished();  // Nm s/rad
  JointVector arm_armature =
      (JointVector() << 0.4, 0.4, 0.2, 0.2, 0.1, 0.1, 0.1).finished();  // kg m^2
  JointVector arm_max_torque =
      (JointVector() << 176, 176, 100, 100, 100, 38, 38).finished();  // Nm (LWR 4+)
  Wsg50Geometry gripper;      // dimensions, stroke, force and mass of the WSG 50
  double finger_kp = 4000.0;  // N/m, finger position gain (force saturates at the limit)
  double finger_kd = 40.0;    // N s/m, finger velocity gain
  double finger_speed = 0.1;  // m/s per finger while opening or closing (WSG 50: up to 0.42)
  double finger_mass = 0.1;   // kg per finger (included in gripper.mass)
  int njmax = 500;            // constraint rows MuJoCo allocates (its stack grows as njmax^2)
  int nconmax = 100;          // contacts MuJoCo allocates (at least 100 + 2 per object piece)

  // False (with a reason in *error when non-null) for non-positive or
  // non-finite values, or a gripper geometry that is not valid.
  bool IsValid(std::string* error = nullptr) const;
};

}  // namespace kg
