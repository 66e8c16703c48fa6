#pragma once
// Ray casting against triangle meshes placed at poses, with Embree 3.
//
// Each mesh is built once into its own bounding volume hierarchy (in its own
// frame M) and placed in the world by an Embree instance at X_WM, so moving a
// mesh (SetPose) only refits the small top-level hierarchy over the instances.
// Casting is thread-safe between Commit() calls; AddMesh, SetPose and Commit
// are not (call them from one thread while no cast runs).

#include <Eigen/Core>
#include <limits>
#include <memory>

#include "runtime/geometry/pose.h"
#include "runtime/geometry/triangle_mesh.h"

namespace kg {

// What one ray hit.
struct RayHit {
  // Ray parameter of the hit: the hit point is origin + t * direction (so t is
  // in units of the direction's length), +inf when nothing was hit.
  float t = std::numeric_limits<float>::infinity();
  int mesh = -1;                                  // id from AddMesh, -1 for no hit
  int face = -1;                                  // face index in that mesh
  Eigen::Vector3f n_W = Eigen::Vector3f::Zero();  // unit outward face normal, world frame
  bool hit() const { return mesh >= 0; }
};

class RayCaster {
 public:
  RayCaster();
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // Adds `mesh_M` (vertices in its own frame M, metres) placed at X_WM and
  // returns its id (0, 1, ... in order of addition). Throws kg::ArgumentError
  // for an empty mesh, non-finite vertices or out-of-range face indices.
  int AddMesh(const TriangleMesh& mesh_M, const Pose& X_WM);
  // Moves mesh `id` to X_WM. Takes effect at the next Commit().
  void SetPose(int id, const Pose& X_WM);
  const Pose& pose(int id) const;
  int num_meshes() const;
  // Rebuilds the top-level hierarchy after AddMesh or SetPose; cheap when
  // nothing changed. Casting before the first Commit() throws kg::ArgumentError.
  void Commit();

  // Casts one ray from origin_W along direction_W (world frame, metres; the
  // direction need not be unit length) over t in [t_near, +inf).
  RayHit Cast(const Eigen::Vector3f& origin_W, const Eigen::Vector3f& direction_W,
              float t_near = 0.0f) const;
  // Casts `n` rays from one origin along the columns of `directions_W`
  // ((3 x n), column-major, world frame) into hits[0..n), in packets of 8.
  // Rays of one call should be coherent (neighbouring pixels) for speed.
  void CastFan(const Eigen::Vector3f& origin_W, const float* directions_W, int n, RayHit* hits,
               float t_near = 0.0f) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kg
