#pragma once
// The frames demonstrations are learned in, and the checks that they are in
// the frame a learner expects:
//   - SEDS: each demo shifted so that its end point is the origin, or a given
//     attractor every demo must end at;
//   - CDS: the grasp frame G of each demo (origin at the grasp point, z_G the
//     approach direction, the gripper coming from negative z_G), built from
//     each demo's end point and final motion direction or from given
//     per-demo grasp poses.
// Errors name the file, the demo and its line, and the flag that fixes them.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "learn/demos_io/demo_set.h"

namespace kg {

// Shifts every demo of `set` so that its last sample is the origin.
void ShiftToEndPoints(DemoSet* set);

// Throws kg::InputError when a demo of `set` ends farther than
// `relative_tolerance` x its path length from `target` (file frame).
void CheckDemosEndAt(const DemoSet& set, const Eigen::VectorXd& target, double relative_tolerance);

// Per-demo grasp frame from the demo itself: origin at its last sample, z_G
// the mean direction of motion over the last `approach_length` (position
// units) of its path, x_G the file's x axis made orthogonal to z_G (its y
// axis when x is within 10 deg of z_G). 3-D demos only; positions and
// velocities are rotated into G.
void ToGraspFrameFromEnd(DemoSet* set, double approach_length);

// Per-demo grasp frame from a pose file `demo,x,y,z,qw,qx,qy,qz` (G in the
// demos' frame, one row per demo id; unit quaternions). Throws
// kg::InputError naming the pose file and line for a bad row or a missing demo.
void ToGraspFrameFromPoses(DemoSet* set, const std::filesystem::path& poses);

struct GraspFrameCheck {
  double max_end_distance = 0;        // position units, worst |last sample| over the demos
  double max_approach_angle_deg = 0;  // worst angle between the final motion and +z_G
};

// Checks demos in G: each ends within `end_tolerance` x its path of the
// origin and moves along +z_G (within `max_angle_deg`) over its last
// `approach_length`. Throws kg::InputError naming the demo, with the hint
// `--frame end` for demos still in the robot base frame.
GraspFrameCheck CheckGraspFrame(const DemoSet& set, double approach_length, double end_tolerance,
                                double max_angle_deg);

}  // namespace kg
