#pragma once
// Nearest-point, inside and ray queries against a triangle surface (closed
// or not), over CGAL's AABB tree of its triangles. The collision
// decomposition (shell_convex_pieces.h) and its two-way measure
// (piece_fit.h) ask these of the object's surface and of the pieces.

#include <Eigen/Core>
#include <memory>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

class SurfaceQueries {
 public:
  // Indexes the non-degenerate faces of `mesh` (metres, any frame; the
  // caller's mesh is copied into the tree). Throws kg::ArgumentError when no
  // face has area.
  explicit SurfaceQueries(const TriangleMesh& mesh);
  ~SurfaceQueries();
  SurfaceQueries(const SurfaceQueries&) = delete;
  SurfaceQueries& operator=(const SurfaceQueries&) = delete;

  // Distance from `p` to the nearest point of the surface, metres.
  double Distance(const Eigen::Vector3d& p) const;
  // The nearest point of the surface to `p`.
  Eigen::Vector3d ClosestPoint(const Eigen::Vector3d& p) const;
  // Inside a closed surface: the majority of three rays in fixed,
  // non-axis directions cross it an odd number of times. Meaningless for an
  // open surface.
  bool IsInside(const Eigen::Vector3d& p) const;
  // The first crossing of the surface by the ray from `p` along the unit
  // direction `d`, beyond `t_near`.
  struct Crossing {
    double t = 0.0;        // metres along the ray; +inf when the ray leaves without one
    bool exiting = false;  // the face crossed faces along the ray (leaving a solid)
  };
  Crossing FirstCrossing(const Eigen::Vector3d& p, const Eigen::Vector3d& d, double t_near) const;
  // Distance from `p` to the surface when `p` lies outside the solid the
  // (closed, outward-oriented) surface bounds, 0 inside. The side comes from
  // the nearest face when the nearest point lies inside that face (p - q
  // along its normal); at an edge or a vertex, where a face's normal cannot
  // tell, from IsInside. Equals `IsInside(p) ? 0 : Distance(p)` up to the
  // parity test's own errors, at the cost of one nearest-point query for
  // most points.
  double OutsideDistance(const Eigen::Vector3d& p) const;
  // The same query signed: OutsideDistance(p) outside, minus the distance to
  // the surface inside (1-Lipschitz, so a point deep inside bounds its
  // neighbours: face_grid.h skips them).
  double SignedDistance(const Eigen::Vector3d& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kg
