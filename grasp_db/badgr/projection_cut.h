#pragma once
// BADGr's cut search in one face-plane projection of a box (see
// box_decomposition.h for the whole method).

#include <Eigen/Core>
#include <optional>
#include <string>

namespace kg {

struct ProjectionCutOptions {
  int grid_cells = 50;            // raster cells along the box's shortest side
  int max_grid_cells = 512;       // cap on cells along either raster axis (bounds memory and time)
  double min_cell_spacing = 2.0;  // cells are at least this many mean point spacings wide
                                  // (sqrt(projected box area / points)), so that sparse samples
                                  // still rasterise to a filled region
  int candidates_per_hull = 64;   // cut end points spread evenly over the hull perimeter
  int points_per_bridge = 9;      // cut end points along each bridging edge, ends included
  double bridge_empty_fraction = 0.4;  // a hull edge bridges a concavity when at least this
                                       // fraction of it runs over empty cells

  bool IsValid(std::string* error) const;
};

// A cut line in the projection plane of box axes (i, j) = ((k + 1) % 3,
// (k + 2) % 3), k = the dropped axis; in 3-D it is the plane through the line
// parallel to box axis k. Coordinates are in the box frame B, metres.
struct ProjectionCut {
  int dropped_axis = 0;                               // k
  Eigen::Vector2d point = Eigen::Vector2d::Zero();    // on the line, (q_i, q_j)
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // unit normal of the line
  double cost = 0.0;       // area(hull left) + area(hull right) - area(hull), m^2; < 0 reduces
  double hull_area = 0.0;  // area of the whole projection's hull, m^2

  // Signed distance of q_B (box frame) from the cut plane, metres.
  double SignedDistance(const Eigen::Vector3d& q_B) const;
};

// The cheapest cut of the projection that drops axis `k` of the box with
// `half_extents` (metres) holding `points_B` (3 x N, box frame): nullopt when
// no hull edge bridges a concavity or no cut reduces the hull area.
std::optional<ProjectionCut> FindProjectionCut(const Eigen::Matrix3Xd& points_B,
                                               const Eigen::Vector3d& half_extents, int k,
                                               const ProjectionCutOptions& options);

}  // namespace kg
