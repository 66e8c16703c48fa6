#pragma once
// A handle swept as a tube between two holes in the outer wall of a
// RevolutionMesh, so the body and the handle form ONE closed 2-manifold
// surface (genus 1) without any boolean operation.
//
// Each attachment is a block of (2 half_rows) x (2 half_columns) grid quads
// centred on profile row `row` and on theta = 0 (the object +x side). The
// block is left out of the wall; its boundary loop (4 (half_rows +
// half_columns) vertices) becomes an end ring of the tube. The tube's centre
// line is the half ellipse, in the object x-z plane,
//   P(t) = (R + reach sin t, 0, z_c - b cos t),  t in [0, pi],
// from the lower attachment (t = 0) to the upper one (t = pi), with R the wall
// radius, z_c the mid height and b half the distance between the rows. Every
// cross-section is the rectangle of the hole, (2 R sin(half_columns 2pi/N))
// wide along y by 2 h thick, h = half the block's height.

#include <vector>

#include "models/revolution_mesh.h"

namespace kg {

struct HandleTubeSpec {
  int lower_row = 0;     // profile index of the lower attachment's centre row
  int upper_row = 0;     // profile index of the upper attachment's centre row
  int half_rows = 1;     // block height, in profile pieces on each side of the row
  int half_columns = 2;  // block width, in angular pieces on each side of theta = 0
  double reach = 0.025;  // metres, semi-axis of the centre line along +x
  int segments = 16;     // tube pieces along the centre line (>= 2)
};

struct HandleTube {
  // (segments + 1) rings of mesh vertex indices; ring 0 and the last ring are
  // the hole loops in the wall.
  std::vector<std::vector<int>> rings;
  // Exact volume the handle adds to the body, cubic metres: section area x
  // centre-line length (Pappus; the length by converged Simpson quadrature of
  // the half-ellipse), plus the two slivers between the wall cylinder and the
  // tube's flat end sections.
  double analytic_volume = 0.0;
};

// Quads to leave out of the body for the two holes.
std::vector<GridQuad> HandleHoleQuads(const HandleTubeSpec& spec, int num_angles);

// Appends the tube to `body` (built with HandleHoleQuads left out). The rows
// of both blocks must lie on one vertical wall (same r) with mirror-symmetric
// row spacing; throws kg::ArgumentError otherwise, or when the tube would
// fold onto itself (section half-height >= the centre line's curvature radius).
HandleTube AddHandleTube(const HandleTubeSpec& spec, RevolutionMesh* body);

}  // namespace kg
