#pragma once
// How well a set of convex pieces covers a closed mesh: seeded Monte Carlo
// over the common bounding box, with exact point-in-convex tests for the
// pieces and the winding number for the solid.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct PieceCoverageOptions {
  int samples = 20000;     // uniform points in the bounding box (cost: samples x faces)
  std::uint32_t seed = 1;  // of the std::mt19937 drawing them
  bool IsValid(std::string* error) const;
};

struct PieceCoverage {
  int samples = 0;
  double box_volume = 0.0;           // cubic metres, the sampled box
  double solid_volume = 0.0;         // cubic metres, MC estimate of the mesh's solid
  double union_volume = 0.0;         // cubic metres, MC estimate of the pieces' union
  double union_outside_solid = 0.0;  // cubic metres, union minus solid (e.g. into cavities)
  double solid_uncovered = 0.0;      // cubic metres, solid minus union
  // Standard error of union_volume (binomial), cubic metres.
  double union_standard_error = 0.0;
};

// Estimates the coverage of the solid bounded by `mesh` (closed, outward,
// metres) by the union of `pieces` (closed convex meshes, same frame).
// Throws kg::ArgumentError for an empty mesh or invalid options.
PieceCoverage EstimatePieceCoverage(const TriangleMesh& mesh,
                                    const std::vector<TriangleMesh>& pieces,
                                    const PieceCoverageOptions& options);

// True when `p` is inside (or on) any of the convex `pieces`.
bool InsideAnyConvexPiece(const std::vector<TriangleMesh>& pieces, const Eigen::Vector3d& p);

// True when every probe point (same frame) is outside the solid bounded by
// `mesh` and outside every convex piece: the pieces leave the cavities
// (a cup's inside) open. True for no probes.
bool CavitiesOpen(const TriangleMesh& mesh, const std::vector<TriangleMesh>& pieces,
                  const std::vector<Eigen::Vector3d>& probes);

}  // namespace kg
