#pragma once
// How closely convex collision pieces follow an object's surface, measured
// both ways (seeded Monte Carlo):
//  - coverage: every surface sample of the object should lie within a small
//    distance of some piece (no material missing where a finger presses);
//  - phantom: every point of every piece should be inside the object or
//    within a small distance of its surface (no material where a finger must
//    go: a cavity, the gap under a handle, the air beside a thin rim).
// "Inside" counts only for a closed object surface; for an open one (a scan,
// a thin shell) a piece point must be near the surface itself.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct PieceFitOptions {
  int surface_samples = 20000;    // object surface points for the coverage distance
  int points_per_piece = 400;     // per piece: its vertices plus this many on its faces and
                                  // this many in its volume, for the phantom distance
  double face_spacing = 0.001;    // metres: and each face on grids of this spacing and of
  double fine_spacing = 0.00025;  // this one where the first leaves more than 1.5 mm possible
                                  // (face_grid.h: the distance outside is 1-Lipschitz)
  std::uint32_t seed = 7;         // of the std::mt19937 drawing them (one stream per piece)
  int threads = 0;                // 0: the machine's cores; the figures do not depend on it
  bool IsValid(std::string* error) const;
};

struct PieceFit {
  int pieces = 0;
  bool closed = false;           // the object surface has no boundary edge (inside counts)
  double coverage_max = 0.0;     // metres, largest distance of a surface sample to the pieces
  double coverage_p99 = 0.0;     // metres, its 99th percentile
  double phantom_max = 0.0;      // metres, largest distance of a piece point outside the
                                 // object to the object's surface
  double phantom_bound = 0.0;    // metres, no point of the pieces' faces is farther outside
                                 // (the grids' bound); at least phantom_max
  int phantom_worst_piece = -1;  // index of the piece holding phantom_max (-1: none outside)
  int surface_samples = 0;
  int piece_points = 0;  // phantom points tested, all pieces
};

// Measures `pieces` (closed convex meshes) against `object` (the surface,
// closed or open), both in the same frame, metres. Throws kg::ArgumentError
// for invalid options, an object without area, or no pieces.
PieceFit MeasurePieceFit(const TriangleMesh& object, const std::vector<TriangleMesh>& pieces,
                         const PieceFitOptions& options = {});

// True when `mesh` bounds a solid for the measure: no boundary edge and
// consistently oriented (a few non-manifold edges of a scan are tolerated).
bool BoundsSolid(const TriangleMesh& mesh);

}  // namespace kg
