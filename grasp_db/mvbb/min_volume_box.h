#pragma once
// Approximate minimum-volume oriented bounding box of a 3-D point set.
//
// Method: for a fixed box axis a the best box is exact: the points are
// projected onto the plane orthogonal to a and the minimum-area rectangle of
// their 2-D hull (rotating calipers) gives the other two axes. The axis is
// searched over the three PCA axes and a Fibonacci set of directions on the
// hemisphere, then the best few are refined by a pattern search on the sphere
// whose step halves down to `min_step` radians. To keep that cheap the search
// runs on the points that are extreme along a set of directions (a superset
// of most hull vertices); the returned box is then fitted to all points along
// the chosen axes, so it always contains every point. The result is a local
// optimum of a sampled search, not a certified minimum; on random point sets
// it came out 0.5-2.6% smaller than the best of 1e5 random rotations
// (tests/grasp_db/mvbb/min_volume_box_test.cc asserts at most 5% larger).

#include <Eigen/Core>
#include <string>

#include "runtime/grasp/oriented_box.h"

namespace kg {

struct MinVolumeBoxOptions {
  int directions = 128;          // axis candidates on the hemisphere (besides the 3 PCA axes)
  int refine_starts = 3;         // best candidates refined by the pattern search
  double min_step = 2e-3;        // radians: the pattern search stops below this step
  int extreme_directions = 300;  // directions on the sphere whose extreme points form the
                                 // search set; 0 = search on all points

  bool IsValid(std::string* error) const;
};

// The box (pose in the points' frame F, axes right-handed) enclosing every
// column of `points_F` (3 x N, N >= 1, any units). A planar or collinear set
// gives zero half extents along the missing directions. Throws
// kg::ArgumentError for an empty or non-finite set or invalid options.
OrientedBox MinVolumeBox(const Eigen::Matrix3Xd& points_F, const MinVolumeBoxOptions& options = {});

// Volume of the tightest box enclosing `points_F` with axes fixed to the
// columns of `R_FB` (orthonormal): the brute-force building block.
double VolumeAlongAxes(const Eigen::Matrix3Xd& points_F, const Eigen::Matrix3d& R_FB);

}  // namespace kg
