#pragma once
// A PNG of an object's collision geometry: three orthographic projections of
// the object frame (top x-y, front x-z, side y-z), each convex piece's
// outline filled in its own colour over the object's vertices in grey, so a
// piece spanning a cavity or missing a rim shows at a glance.

#include <filesystem>
#include <string>

#include "runtime/geometry/collision_geometry.h"

namespace kg {

// Draws `geometry` with `title` and writes the PNG atomically. Throws
// kg::InputError naming the file when it cannot be written.
void DrawPiecesFigure(const CollisionGeometry& geometry, const std::string& title,
                      const std::filesystem::path& png);

}  // namespace kg
