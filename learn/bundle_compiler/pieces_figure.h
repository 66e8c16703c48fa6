#pragma once
// A PNG of an object's bundle: three orthographic projections of the object
// frame (top x-y, front x-z, side y-z), each convex piece's outline filled in
// its own colour over the (repaired) object mesh's vertices in grey, so a
// piece spanning a cavity or missing a rim shows at a glance, and the given
// grasps on top: the two open pads (black dots) joined by the closing line
// and the approach (red, the last 3 cm before the grasp centre).

#include <filesystem>
#include <string>
#include <vector>

#include "runtime/geometry/collision_geometry.h"
#include "runtime/grasp/grasp.h"

namespace kg {

// Draws `geometry` and `grasps` (object frame; none: the pieces only) with
// `title` and writes the PNG atomically. Throws kg::InputError naming the
// file when it cannot be written.
void DrawPiecesFigure(const CollisionGeometry& geometry, const std::vector<Grasp>& grasps,
                      const std::string& title, const std::filesystem::path& png);

}  // namespace kg
