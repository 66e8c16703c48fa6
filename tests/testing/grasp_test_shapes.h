#pragma once
// Small closed solids built directly as triangle meshes for the grasp
// database tests (outward-oriented, watertight).

#include <Eigen/Core>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg::testing {

// The prism over a polygon (counter-clockwise in the xy plane, star-shaped
// from its first vertex) from z = z0 to z = z1.
inline TriangleMesh ExtrudePolygon(const std::vector<Eigen::Vector2d>& poly, double z0, double z1) {
  const int n = static_cast<int>(poly.size());
  TriangleMesh m;
  m.vertices.resize(3, 2 * n);
  for (int i = 0; i < n; ++i) {
    m.vertices.col(i) = Eigen::Vector3d(poly[i].x(), poly[i].y(), z0);
    m.vertices.col(n + i) = Eigen::Vector3d(poly[i].x(), poly[i].y(), z1);
  }
  std::vector<Eigen::Vector3i> f;
  for (int i = 1; i + 1 < n; ++i) {
    f.emplace_back(0, i + 1, i);          // bottom, facing -z
    f.emplace_back(n, n + i, n + i + 1);  // top, facing +z
  }
  for (int i = 0; i < n; ++i) {
    const int a = i, b = (i + 1) % n;
    f.emplace_back(a, b, n + b);
    f.emplace_back(a, n + b, n + a);
  }
  m.faces.resize(3, f.size());
  for (size_t k = 0; k < f.size(); ++k) m.faces.col(k) = f[k];
  return m;
}

// An axis-aligned box with the given centre and half extents, metres.
inline TriangleMesh BoxMesh(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  const std::vector<Eigen::Vector2d> rect = {{centre.x() - half.x(), centre.y() - half.y()},
                                             {centre.x() + half.x(), centre.y() - half.y()},
                                             {centre.x() + half.x(), centre.y() + half.y()},
                                             {centre.x() - half.x(), centre.y() + half.y()}};
  return ExtrudePolygon(rect, centre.z() - half.z(), centre.z() + half.z());
}

// An L-shaped solid: two bars of length `arm` and thickness `t` meeting at
// the origin in the xy plane, extruded over z in [0, depth].
inline TriangleMesh LShapeMesh(double arm, double t, double depth) {
  return ExtrudePolygon({{0, 0}, {arm, 0}, {arm, t}, {t, t}, {t, arm}, {0, arm}}, 0.0, depth);
}

}  // namespace kg::testing
