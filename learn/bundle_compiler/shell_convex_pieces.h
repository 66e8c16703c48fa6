#pragma once
// Convex collision pieces for an imported mesh that keep thin walls and open
// cavities (MuJoCo collides meshes by their convex hulls, so a bowl, a cup or
// a wine glass needs pieces that follow its 2-4 mm walls).
//
// The surface is sampled densely (about one point per sample_spacing^2) and
// each sample gets a short segment of material: on a closed surface from the
// sample inward along its normal to the opposite side of the wall (a ray
// cast), at most max_depth_rel x the bounding diagonal deep; on an open
// surface (a scan, a shell) a slab of +-sheet_half_thickness about it. The
// samples are split recursively (at the mean, across one of their positions'
// two widest principal axes or across the widest axis of their normals,
// whichever gives the halves that reach least outside) and each group's piece is the convex hull of
// its segments' ends. A group is split again while its piece reaches more than split_tolerance
// outside the object (the hull bridging a cavity, a handle's gap or the inside of a curved wall),
// worst first, until every piece is within it or max_pieces is reached; then neighbouring groups
// are merged where their joint piece stays within it, and every piece is checked again with more
// points. So pieces are large where the object is convex and small along curved thin walls; no
// piece spans a cavity, and every surface sample lies in a piece. The shipped kitchenware brings
// exact pieces of its own.

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct ShellPiecesOptions {
  int max_pieces = 128;                  // more needed: kg::InputError
  double split_tolerance = 0.0019;       // metres, a piece's largest reach outside the object
  double sample_spacing = 0.002;         // metres, surface samples about this far apart
  int max_samples = 60000;               // cap of the samples (the spacing grows beyond it)
  double sheet_half_thickness = 0.0005;  // metres, slab about an open surface
  double max_depth_rel = 0.15;           // inward depth cap, x the bounding diagonal (closed)
  double depth_per_width = 0.25;         // and x the diagonal of the group's samples
  int unsplit_above = 4000;              // groups of more samples are split without a hull
  std::uint32_t seed = 1;                // of the std::mt19937 drawing the samples
  int threads = 0;                       // 0: the machine's cores; the pieces do not depend on it
  bool fit_to_max_pieces = false;        // when more are needed: merge the neighbours that reach
                                         // least until max_pieces are left (no error)

  bool IsValid(std::string* error) const;
};

struct ShellPiecesResult {
  std::vector<TriangleMesh> pieces;  // closed outward convex hulls, the mesh's frame, metres
  bool closed = false;               // the surface bounds a solid (inward segments used)
  int samples = 0;                   // surface samples
  double worst_reach = 0.0;          // metres, largest estimated reach outside the object
  bool within_tolerance = true;      // worst_reach <= split_tolerance
  int hull_evaluations = 0;          // groups whose hull was built and checked
  int split_groups = 0;              // groups after the first splitting, before the merge
  int final_splits = 0;              // groups split again after the final, finer check
};

// Throws kg::ArgumentError for invalid options or a mesh without area, and,
// unless fit_to_max_pieces, kg::InputError naming `name` when max_pieces do
// not bring every piece within split_tolerance of the object.
ShellPiecesResult ShellConvexPieces(const TriangleMesh& mesh, const std::string& name,
                                    const ShellPiecesOptions& options = {});

}  // namespace kg
