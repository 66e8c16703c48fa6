#pragma once
// The largest value of a 1-Lipschitz function (a distance) over the faces of
// a triangle mesh, with a bound: points on each face in rows parallel to its
// longest edge, `spacing` apart, each row's points `spacing` apart, so that
// every point of the face lies within spacing / sqrt(2) of one of them and
// the function's largest value over the face exceeds the largest found by
// at most that much (random samples promise nothing of the kind).

#include <Eigen/Core>
#include <functional>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

// Calls `visit` with the grid points of the triangle (a, b, c) at `spacing`
// (metres): about area / spacing^2 + perimeter / spacing points.
void VisitTriangleGrid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       double spacing, const std::function<void(const Eigen::Vector3d&)>& visit);

struct FaceMax {
  double found = 0.0;  // largest value at a grid point
  double bound = 0.0;  // the function's largest value over the faces is at most this
  int points = 0;      // grid points evaluated
  int skipped = 0;     // grid points bounded by the last one evaluated, not evaluated
  Eigen::Vector3d argmax = Eigen::Vector3d::Zero();  // the grid point holding `found`
};

// The largest value of max(0, fn) over every face, `fn` 1-Lipschitz (a
// signed distance, negative inside, lets deep points bound their
// neighbours): each face on a grid of `coarse` spacing, and again at `fine`
// where the coarse grid leaves the bound above `refine_above`. A grid point
// whose value cannot exceed the face's largest so far (the last value
// evaluated plus the distance from its point) is not evaluated: `found` is
// the same as with every point evaluated, at a fraction of the queries.
// Stops early (bound and found then of the faces seen so far) once `found`
// exceeds `stop_above`. Throws kg::ArgumentError unless 0 < fine <= coarse.
FaceMax LipschitzFaceMax(const TriangleMesh& mesh,
                         const std::function<double(const Eigen::Vector3d&)>& fn, double coarse,
                         double fine, double refine_above, double stop_above);

}  // namespace kg
