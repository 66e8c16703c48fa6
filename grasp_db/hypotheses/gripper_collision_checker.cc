#include "grasp_db/hypotheses/gripper_collision_checker.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/collision.h>

#include <cmath>
#include <string>
#include <vector>

#include "runtime/common/error.h"

namespace kg {

struct GripperCollisionChecker::Impl {
  fcl::BVHModel<fcl::OBBd> mesh;   // OBB: builds twice as fast as OBBRSS, collides as fast
  Eigen::AlignedBox3d bounds_O;    // the mesh's axis-aligned bounds
  fcl::CollisionRequestd request;  // boolean query: first contact, no contact details
};

GripperCollisionChecker::GripperCollisionChecker(const TriangleMesh& mesh_O,
                                                 const ObjectRayCaster& rays,
                                                 const Wsg50Geometry& gripper,
                                                 std::optional<double> support_z_O)
    : impl_(std::make_unique<Impl>()), rays_(rays), gripper_(gripper), support_z_(support_z_O) {
  std::string why;
  KG_CHECK_ARG(gripper.IsValid(&why), "invalid gripper: ", why);
  KG_CHECK_ARG(!support_z_O || std::isfinite(*support_z_O), "support_z_O must be finite");
  KG_CHECK_ARG(!mesh_O.empty(), "mesh has no faces");
  std::vector<fcl::Vector3d> vertices(mesh_O.num_vertices());
  for (Eigen::Index i = 0; i < mesh_O.num_vertices(); ++i) vertices[i] = mesh_O.vertices.col(i);
  std::vector<fcl::Triangle> triangles(mesh_O.num_faces());
  for (Eigen::Index f = 0; f < mesh_O.num_faces(); ++f) {
    triangles[f] = fcl::Triangle(mesh_O.faces(0, f), mesh_O.faces(1, f), mesh_O.faces(2, f));
  }
  impl_->mesh.beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  impl_->mesh.addSubModel(vertices, triangles);
  impl_->mesh.endModel();
  impl_->mesh.computeLocalAABB();
  impl_->request.num_max_contacts = 1;
  impl_->request.enable_contact = false;
  impl_->request.gjk_solver_type = fcl::GJKSolverType::GST_LIBCCD;
  impl_->bounds_O = BoundingBox(mesh_O);
}

GripperCollisionChecker::~GripperCollisionChecker() = default;

bool GripperCollisionChecker::Collides(const OrientedBox& box_O) const {
  // A box whose bounds miss the mesh's bounds can neither touch nor be inside it.
  const Eigen::Vector3d reach = box_O.X_FB.linear().cwiseAbs() * box_O.half_extents;
  const Eigen::AlignedBox3d bounds(box_O.center() - reach, box_O.center() + reach);
  if (support_z_ && bounds.min().z() < *support_z_) return true;
  if (!bounds.intersects(impl_->bounds_O)) return false;
  const fcl::Boxd shape(2.0 * box_O.half_extents);
  fcl::CollisionResultd result;
  fcl::collide(&shape, box_O.X_FB, &impl_->mesh, fcl::Transform3d::Identity(), impl_->request,
               result);
  if (result.isCollision()) return true;
  return rays_.IsInside(box_O.center());
}

GripperCollision GripperCollisionChecker::Check(const Pose& X_OG, double opening,
                                                double sweep) const {
  GripperCollision c;
  c.palm = PalmCollides(X_OG, sweep);
  c.finger_a = FingerCollides(X_OG, Finger::kA, opening, sweep);
  c.finger_b = FingerCollides(X_OG, Finger::kB, opening, sweep);
  return c;
}

bool GripperCollisionChecker::PalmCollides(const Pose& X_OG, double sweep) const {
  return Collides(gripper_.PalmBox(sweep).Transformed(X_OG));
}

bool GripperCollisionChecker::FingerCollides(const Pose& X_OG, Finger f, double opening,
                                             double sweep) const {
  return Collides(gripper_.FingerBox(f, opening, sweep).Transformed(X_OG));
}

}  // namespace kg
