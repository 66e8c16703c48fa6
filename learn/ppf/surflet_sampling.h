#pragma once
// Surflets of a mesh at a given spacing, and the mesh diameter: what the PPF
// model builder samples its model and refinement clouds with.

#include <random>

#include "runtime/geometry/surflet.h"
#include "runtime/geometry/triangle_mesh.h"

namespace kg {

// Largest distance between two mesh vertices, metres. The diameter of a
// polyhedron is attained at vertices, so this is exact for meshes of up to
// 8000 vertices; larger meshes use the 8000 vertices farthest from the
// bounding-box centre (exact unless the diameter pair lies inside that set's
// complement, which needs a very uneven vertex distribution).
double MeshDiameter(const TriangleMesh& mesh);

// Surflets spaced about `step` metres apart: a dense area-uniform sample
// (about `density` per step^2 of area, normals from the faces) thinned by
// Poisson-disk rejection in random order. A candidate is rejected when a kept
// surflet lies within `step` and its normal is within `normal_angle` radians,
// so the two sides of a thin wall both survive. Throws kg::ArgumentError for
// an empty mesh or a non-positive step.
Surflets SampleSurfletsEvenly(const TriangleMesh& mesh, double step, double normal_angle,
                              std::mt19937& rng, double density = 12.0);

// The Poisson-disk thinning of SampleSurfletsEvenly on given surflets (e.g. a
// sensor cloud's points with estimated normals), in random order from `rng`.
Surflets ThinSurflets(const Surflets& dense, double step, double normal_angle, std::mt19937& rng);

}  // namespace kg
