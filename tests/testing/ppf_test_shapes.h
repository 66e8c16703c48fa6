#pragma once
// Small closed meshes built in code for the PPF and segmentation tests.

#include "runtime/geometry/pose.h"
#include "runtime/geometry/surflet.h"
#include "runtime/geometry/triangle_mesh.h"

namespace kg::testing {

// A capped cone frustum about z from z = 0 (radius r0) to `height` (radius
// r1), outward faces. With r0 != r1 it has no symmetry but the one about z.
TriangleMesh MakeFrustum(double r0, double r1, double height, int segments = 64);

// A prism of about 12 x 7 x 6 cm over an irregular convex heptagon (no
// rotational symmetry; several faces are visible from any direction).
TriangleMesh MakeIrregularPrism();

// Surflets of `mesh` visible from a camera at `eye_O` (object frame): a
// dense sample keeping only points whose normal faces the eye and that no
// face occludes (ray test), mapped into the scene by X_SO.
Surflets VisibleSurflets(const TriangleMesh& mesh, const Eigen::Vector3d& eye_O, const Pose& X_SO,
                         int samples, unsigned seed);

}  // namespace kg::testing
