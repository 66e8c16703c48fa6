#pragma once
// A closed, outward-oriented triangle mesh of revolution about the object z
// axis, built from a profile polyline, keeping its (profile x angle) grid so
// features can be cut into it (the mug's handle holes).
//
// Vertex (i, j) lies at (r_i cos(theta_j), r_i sin(theta_j), z_i) with
// theta_j = 2 pi j / N; the first and last profile points are on the axis and
// become single pole vertices. Quad (i, j) spans profile points i..i+1 and
// angles j..j+1; it is two triangles, or one next to a pole.

#include <Eigen/Core>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct GridQuad {
  int i = 0;  // profile piece, [0, M)
  int j = 0;  // angular piece, [0, N)
};

struct RevolutionMesh {
  TriangleMesh mesh;           // object frame, metres; closed unless quads were omitted
  int num_profile_points = 0;  // M + 1
  int num_angles = 0;          // N

  // Index into mesh.vertices of grid vertex (i, j); j is taken modulo N, and
  // both poles ignore j.
  int VertexIndex(int i, int j) const;
};

// Revolves `profile_rz` ((2 x M+1), metres, r >= 0, r = 0 exactly at both ends
// and r > 0 in between, counter-clockwise with the solid on its left) with
// `num_angles` >= 3 angular pieces, leaving out the quads in `omitted`.
// Throws kg::ArgumentError on an invalid profile or quad.
RevolutionMesh BuildRevolutionMesh(const Eigen::Matrix2Xd& profile_rz, int num_angles,
                                   const std::vector<GridQuad>& omitted = {});

}  // namespace kg
