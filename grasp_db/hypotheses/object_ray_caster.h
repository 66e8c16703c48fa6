#pragma once
// Ray queries against one object mesh in its own frame O: first hits (for
// closing fingers) and an inside test. Built on the camera's Embree ray
// caster (runtime/raycast/ray_caster.h); thread-safe after construction.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

class RayCaster;

// Where a ray met the surface.
struct SurfaceHit {
  double t = 0.0;                                  // metres along the unit direction
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();   // hit point, object frame
  Eigen::Vector3d n_O = Eigen::Vector3d::UnitZ();  // unit outward face normal, object frame
};

class ObjectRayCaster {
 public:
  // Builds the hierarchy over `mesh_O` (object frame, metres). Throws
  // kg::ArgumentError for an empty mesh, non-finite vertices or bad indices.
  explicit ObjectRayCaster(const TriangleMesh& mesh_O);
  ~ObjectRayCaster();
  ObjectRayCaster(const ObjectRayCaster&) = delete;
  ObjectRayCaster& operator=(const ObjectRayCaster&) = delete;

  // First hit from origin_O along the unit direction dir_O with t in [0, max_t].
  std::optional<SurfaceHit> Cast(const Eigen::Vector3d& origin_O, const Eigen::Vector3d& dir_O,
                                 double max_t) const;

  // Exits minus entries of the surface along the whole ray (a winding number
  // along one ray): 1 inside a closed mesh, 0 outside, and still >= 1 inside
  // overlapping closed parts (where a plain parity count says "outside").
  int CrossingNumber(const Eigen::Vector3d& origin_O, const Eigen::Vector3d& dir_O) const;

  // True when the majority of three crossing numbers along fixed, mutually
  // skew directions is positive (robust to a ray grazing an edge).
  bool IsInside(const Eigen::Vector3d& p_O) const;

 private:
  std::unique_ptr<RayCaster> caster_;
  Eigen::Matrix3Xd normals_O_;  // (3 x F) unit outward face normals
};

}  // namespace kg
