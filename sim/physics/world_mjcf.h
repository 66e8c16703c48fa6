#pragma once
// MJCF text of the simulated world of a scene, generated in memory:
//   - the table: a box the robot collides with, and a plane at the top
//     surface the objects rest on (MuJoCo makes several contacts for
//     plane-mesh pairs, one for box-mesh pairs);
//   - each object as a free body made of its convex pieces (MuJoCo collides
//     a mesh by its convex hull, so hollow objects keep their cavities only
//     through the decomposition), at scene X_WO, mass from a density;
//   - the arm on its base at scene X_WB, one body per DH link, hinge joints
//     with the model's limits, position actuators, capsule links;
//   - the WSG 50 on the flange: palm and two fingers on slide joints driven
//     by force-limited motors, each finger a grid of condim 4 boxes.
// Collision classes: objects collide with everything; the robot (arm and
// gripper) collides with objects and the table box but not with itself.

#include <string>

#include "runtime/arm/arm_model.h"
#include "sim/physics/sim_world_options.h"
#include "sim/scene/scene.h"

namespace kg {

// Names of generated elements (k = 1..7 for arm joints, i into scene.objects).
std::string ObjectBodyName(int i);
std::string ArmJointName(int k);
std::string ArmActuatorName(int k);
inline constexpr const char* kGripperBodyName = "wsg50";  // frame = the flange F
inline constexpr const char* kTableGeomName = "table";    // the box only the robot collides with
inline constexpr const char* kTableTopGeomName = "table_top";  // the plane the objects stand on
std::string FingerJointName(Finger f);
std::string FingerActuatorName(Finger f);
std::string FingerBodyName(Finger f);  // the finger's geoms are its pad cells

// The world as MJCF. Throws kg::ArgumentError for invalid options or arm
// model, or an object without convex pieces (load its geometry first).
std::string WorldMjcf(const Scene& scene, const ArmModel& arm, const SimWorldOptions& options);

}  // namespace kg
