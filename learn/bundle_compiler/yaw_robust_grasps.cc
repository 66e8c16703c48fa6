#include "learn/bundle_compiler/yaw_robust_grasps.h"

#include <cmath>

#include "grasp_db/hypotheses/finger_closing.h"
#include "grasp_db/hypotheses/gripper_collision_checker.h"
#include "grasp_db/hypotheses/object_ray_caster.h"
#include "runtime/common/error.h"

namespace kg {

bool YawRobustOptions::IsValid(std::string* error) const {
  if (yaws >= 1 && width_tolerance > 0.0) return true;
  if (error) *error = "yaws must be at least 1 and width_tolerance positive";
  return false;
}

YawRobustResult KeepYawRobustGrasps(const GraspSet& grasps, const TriangleMesh& mesh_O,
                                    const Wsg50Geometry& gripper, const YawRobustOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid YawRobustOptions: ", why);
  KG_CHECK_ARG(!mesh_O.empty(), "the mesh is empty");
  const ObjectRayCaster rays(mesh_O);
  const GripperCollisionChecker checker(mesh_O, rays, gripper);
  std::vector<Grasp> kept;
  YawRobustResult out;
  for (const Grasp& g : grasps.grasps()) {
    ++out.tested;
    bool robust = true;
    for (int k = 1; k < options.yaws && robust; ++k) {
      const Pose X_OG = MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 2.0 * M_PI * k / options.yaws),
                                 Eigen::Vector3d::Zero()) *
                        g.X_OG;
      if (checker.Check(X_OG, g.opening, g.standoff).any()) {
        robust = false;
        break;
      }
      const auto contacts = CloseGripper(rays, gripper, X_OG, g.opening);
      robust = contacts && std::abs(contacts->width - g.width) <= options.width_tolerance;
    }
    if (robust) kept.push_back(g);
  }
  out.kept = static_cast<int>(kept.size());
  out.grasps = GraspSet(std::move(kept), grasps.boxes(), grasps.info());
  return out;
}

}  // namespace kg
