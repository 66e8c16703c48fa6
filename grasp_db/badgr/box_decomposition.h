#pragma once
// BADGr box decomposition (after Huebner et al. 2008; Huebner 2012): a
// hierarchy of minimum-volume oriented boxes approximating an object's shape.
//
// The mesh is sampled to surface points and the root box is fitted to them.
// Boxes are taken smallest first; for each, the points are projected onto its
// three face planes, each projection is rasterised (cell = shortest box side /
// grid_cells) and its 2-D convex hull taken. Candidate cut lines run between
// points placed along the hull edges, at least one of them on an edge that
// bridges a concavity (an edge mostly over empty cells); a cut's cost is
// area(hull left) + area(hull right) - area(hull). The cheapest cut of each
// projection (best first) splits the box's points by the plane through the
// line, orthogonal to the projection plane; both sides get their own
// minimum-volume box. The split is accepted when the total volume of all
// boxes after it, divided by the total before, is below max_gain and each
// side keeps at least min_points points; otherwise the next projection's cut
// is tried, and a box with no accepted cut is final.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "grasp_db/badgr/projection_cut.h"
#include "grasp_db/mvbb/min_volume_box.h"
#include "runtime/geometry/triangle_mesh.h"
#include "runtime/grasp/oriented_box.h"

namespace kg {

struct BoxDecompositionOptions {
  int num_points = 3000;     // surface samples of the mesh
  double max_gain = 0.99;    // accept a split when volume after / before < max_gain
  int min_points = 5;        // each side of a split keeps at least this many points (> 4)
  ProjectionCutOptions cut;  // rasterising and cut search (grid_cells = 50 per shortest side)
  int max_boxes = 12;        // stop splitting at this many boxes
  MinVolumeBoxOptions box;   // fitting of every box

  bool IsValid(std::string* error) const;
};

struct BoxDecomposition {
  std::vector<OrientedBox> boxes;  // final boxes, object frame (X_FB = X_OB)
  Eigen::Matrix3Xd points_O;       // (3 x N) the surface samples, object frame, metres
  std::vector<int> point_box;      // (N) index of the box each sample ended in
  int splits_tried = 0;            // candidate cuts whose two sides were fitted
  int splits_accepted = 0;
  double root_volume = 0.0;   // cubic metres, the single box around all samples
  double total_volume = 0.0;  // cubic metres, sum over the final boxes
};

// Samples `mesh_O` (num_points, uniformly by area, drawing from `rng`) and
// decomposes the samples. Throws kg::ArgumentError for an empty mesh or
// invalid options.
BoxDecomposition DecomposeIntoBoxes(const TriangleMesh& mesh_O,
                                    const BoxDecompositionOptions& options, std::mt19937& rng);

// Decomposes given points (3 x N, N >= 1, object frame).
BoxDecomposition DecomposePoints(const Eigen::Matrix3Xd& points_O,
                                 const BoxDecompositionOptions& options);

}  // namespace kg
