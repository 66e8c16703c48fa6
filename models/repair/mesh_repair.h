#pragma once
// Repair of users' meshes into a closed, outward-oriented surface.
//
// The steps, in order (each counted in the report):
//   1. weld boundary vertices closer than weld_tolerance_rel x the bounding
//      diagonal (CAD exporters leave seams whose copies differ by round-off;
//      vertices inside closed parts of the surface are never moved);
//   2. drop faces that the weld made degenerate (a repeated vertex) and
//      duplicate faces (the same three vertices);
//   3. orient the faces consistently; a non-manifold edge or vertex is split
//      so that each sheet through it becomes manifold (CGAL
//      orient_polygon_soup and duplicate_non_manifold_vertices);
//   4. remove zero-area (collinear) faces by edge collapses and flips (CGAL
//      remove_degenerate_faces);
//   5. fill holes whose boundary is at most max_hole_edges edges long and at
//      most max_hole_size_rel x the diagonal across (CGAL
//      triangulate_and_refine_hole);
//   6. drop components of fewer than max(4, 1 %) of the faces that the
//      steps above cut off (CGAL keep_large_connected_components);
//   7. orient the closed surface outward (CGAL orient_to_bound_a_volume).
// When that leaves the surface open (a scan with a missing side, an open
// sheet), the repair falls back to a watertight wrap of the input surface
// (CGAL alpha_wrap_3, alpha = wrap_alpha_rel x diagonal, offset
// wrap_offset_rel x diagonal), which is closed and outward by construction.
// The result is closed by the one rule every builder uses:
// MeshTopology::watertight() (no boundary, no non-manifold, no misoriented edge).

#include <string>
#include <vector>

#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct MeshRepairOptions {
  double weld_tolerance_rel = 1e-4;  // x bounding diagonal; 17 um on a 17 cm can
  int max_hole_edges = 200;          // longer boundaries are not filled
  double max_hole_size_rel = 0.25;   // x diagonal: bounding diagonal of the hole's boundary
  bool allow_wrap = true;            // false: an open result is an error instead of wrapped
  bool force_wrap = false;           // wrap even when the steps above close the surface
  double wrap_alpha_rel = 0.02;      // x diagonal: smallest cavity/opening the wrap enters
  double wrap_offset_rel = 0.001;    // x diagonal: distance of the wrap from the input surface
  bool IsValid(std::string* error) const;
};

struct MeshRepairReport {
  MeshTopology before;                        // of the input
  MeshTopology after;                         // of the result
  double weld_tolerance = 0;                  // metres
  std::int64_t vertices_welded = 0;           // vertices merged into another
  std::int64_t degenerate_faces_removed = 0;  // repeated vertex after the weld, or zero area
  std::int64_t duplicate_faces_removed = 0;
  std::int64_t faces_reoriented = 0;     // flipped to agree with their neighbours
  std::int64_t non_manifold_splits = 0;  // vertices duplicated to split non-manifold edges/vertices
  std::int64_t holes_filled = 0;
  std::int64_t hole_faces_added = 0;
  std::int64_t small_components_removed = 0;
  std::int64_t holes_left = 0;             // too large to fill (then the surface was wrapped)
  bool flipped_outward = false;            // the whole surface was inside out
  bool wrapped = false;                    // the result is the alpha wrap of the input
  double wrap_alpha = 0, wrap_offset = 0;  // metres, when wrapped
  double seconds = 0;

  // Nothing was changed: the input was closed and clean.
  bool untouched() const;
  // One line: what was repaired ("nothing: the mesh is closed" when untouched).
  std::string BriefReport() const;
};

struct RepairedMesh {
  TriangleMesh mesh;  // closed, outward, same frame and units as the input
  MeshRepairReport report;
};

// Repairs `mesh` (any frame, metres). Throws kg::ArgumentError for invalid
// options or an empty mesh, and kg::InputError (prefixed with `label`) when
// the result is not closed (the wrap is disallowed, or it failed).
RepairedMesh RepairMesh(const TriangleMesh& mesh, const std::string& label,
                        const MeshRepairOptions& options = {});

}  // namespace kg
