#pragma once
// Small closed meshes built in code for the PPF and segmentation tests.

#include "runtime/geometry/surflet.h"
#include "runtime/geometry/triangle_mesh.h"
#include "runtime/geometry/pose.h"

namespace kg::testing {

// A capped cylinder about z from z = 0 to `height`, outward faces.
TriangleMesh MakeCylinder(double radius, double height, int segments = 64);

// An irregular tetrahedron of about 10 cm (no rotational symmetry).
TriangleMesh MakeIrregularTetrahedron();

// Surflets of `mesh` visible from a camera at `eye_O` (object frame): a
// dense sample keeping only points whose normal faces the eye and that no
// face occludes (ray test), mapped into the scene by X_SO.
Surflets VisibleSurflets(const TriangleMesh& mesh, const Eigen::Vector3d& eye_O, const Pose& X_SO, int samples,
                         unsigned seed);

}  // namespace kg::testing
