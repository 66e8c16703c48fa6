#pragma once
// Grasps that hold whatever the object's yaw about its symmetry axis. The
// runtime cannot see the yaw of an object declared symmetric about z (PPF
// detection collapses it), so it may execute a stored grasp at any yaw. For
// an object that is symmetric but for a feature (the mug's handle), a grasp
// planned on the feature, or one whose fingers pass it, fails at most yaws.
// This keeps only the grasps that, turned about the object z axis to every
// one of `yaws` evenly spaced angles, still clear the object (FCL, the
// gripper swept over the standoff, plus the inside test) and close on
// contacts as wide as the stored grasp (within width_tolerance).

#include <string>

#include "runtime/geometry/triangle_mesh.h"
#include "runtime/grasp/grasp_set.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg {

struct YawRobustOptions {
  int yaws = 24;                   // turns tested, evenly over a full turn (>= 1)
  double width_tolerance = 0.003;  // m between the turned and the stored contact width
  bool IsValid(std::string* error) const;
};

struct YawRobustResult {
  GraspSet grasps;  // the robust grasps, the set's boxes and info kept
  int tested = 0;
  int kept = 0;
};

// `mesh_O` is the object the grasps were planned on (object frame, metres).
// Throws kg::ArgumentError for invalid options, an empty mesh or an invalid gripper.
YawRobustResult KeepYawRobustGrasps(const GraspSet& grasps, const TriangleMesh& mesh_O,
                                    const Wsg50Geometry& gripper,
                                    const YawRobustOptions& options = {});

}  // namespace kg
