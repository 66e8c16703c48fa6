#pragma once
// How high to lift a grasped object. A two-finger pinch that holds little
// moment lets the object turn about the grasp centre under gravity: a plate
// pinched at its rim swings down until it hangs below the fingers, and a
// 10 cm lift leaves its far edge on the table. So the lift is at least
// min_height, and high enough that the sphere about the grasp centre through
// the object's farthest point ends swing_clearance above the table: the
// object clears the table whatever way it turns in the fingers. For a grasp
// high on a compact object (a mug's handle, a glass's bowl) that is
// min_height.

#include <Eigen/Core>
#include <string>

#include "runtime/geometry/collision_geometry.h"

namespace kg {

struct LiftRule {
  double min_height = 0.10;       // m straight up in W
  double swing_clearance = 0.02;  // m between the swing sphere and the table at the top

  bool IsValid(std::string* error) const;
};

// Largest distance (m) from p_O (object frame) to the object's surface
// mesh: the radius of the sphere the object can swing through about p_O.
// Throws kg::ArgumentError for a mesh without vertices.
double SwingRadius(const CollisionGeometry& geometry, const Eigen::Vector3d& p_O);

// Lift height (m) for a grasp centre `height` m above the table whose swing
// radius is `swing_radius` m.
double LiftHeight(const LiftRule& rule, double swing_radius, double height);

}  // namespace kg
