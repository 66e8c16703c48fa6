#pragma once
// Collision checks of the WSG 50 model against an object mesh with FCL.
//
// The mesh goes into FCL's OBB hierarchy; boxes are tested with FCL's
// libccd solver. FCL's collide() tests surfaces only: a box entirely inside the object
// reports no contact. So a box that does not touch the surface is also tested
// for lying inside: its centre is tested with the object's ray caster (one
// point decides, because a box that crosses no triangle is wholly inside or
// wholly outside a closed surface).

#include <memory>
#include <optional>

#include "grasp_db/hypotheses/object_ray_caster.h"
#include "runtime/geometry/pose.h"
#include "runtime/geometry/triangle_mesh.h"
#include "runtime/grasp/oriented_box.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg {

// Which parts of the gripper hit the object.
struct GripperCollision {
  bool palm = false;
  bool finger_a = false;  // the -x_G finger
  bool finger_b = false;  // the +x_G finger
  bool any() const { return palm || finger_a || finger_b; }
};

class GripperCollisionChecker {
 public:
  // Builds FCL's OBB hierarchy over `mesh_O` (object frame, metres; a
  // closed surface). `rays` is the same object's ray caster, used for the
  // inside test; it must outlive the checker. `support_z_O` (metres, object
  // frame), when given, is the height of the support plane below which no
  // part may go. Throws kg::ArgumentError for an empty mesh, an invalid
  // gripper or a non-finite support height.
  GripperCollisionChecker(const TriangleMesh& mesh_O, const ObjectRayCaster& rays,
                          const Wsg50Geometry& gripper,
                          std::optional<double> support_z_O = std::nullopt);
  ~GripperCollisionChecker();
  GripperCollisionChecker(const GripperCollisionChecker&) = delete;
  GripperCollisionChecker& operator=(const GripperCollisionChecker&) = delete;

  const Wsg50Geometry& gripper() const { return gripper_; }
  const std::optional<double>& support_z() const { return support_z_; }

  // True when `box_O` (pose in O) intersects the surface, lies inside the
  // object or reaches below the support plane.
  bool Collides(const OrientedBox& box_O) const;

  // The gripper with its tool frame at X_OG and the fingers `opening` metres
  // apart, each part swept back along -z_G by `sweep` metres (the volume it
  // passes through when approaching from the pre-grasp pose).
  GripperCollision Check(const Pose& X_OG, double opening, double sweep) const;
  // The parts one at a time (same conventions as Check).
  bool PalmCollides(const Pose& X_OG, double sweep) const;
  bool FingerCollides(const Pose& X_OG, Finger f, double opening, double sweep) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const ObjectRayCaster& rays_;
  Wsg50Geometry gripper_;
  std::optional<double> support_z_;
};

}  // namespace kg
