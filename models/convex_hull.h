#pragma once
// 3-D convex hull of a point set (incremental, exact orientation from the
// horizon, a distance tolerance for coplanar points).

#include <Eigen/Core>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

// The hull of `points` ((3 x n), metres, any frame) as a closed,
// outward-oriented triangle mesh whose vertices are the hull's extreme points
// (points within 1e-9 x the bounding diagonal of a face plane count as on it;
// coplanar faces come out as several triangles). Throws kg::ArgumentError
// when n < 4, a coordinate is not finite, or the points are (nearly) coplanar.
TriangleMesh ConvexHull(const Eigen::Matrix3Xd& points);

}  // namespace kg
