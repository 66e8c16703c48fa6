#pragma once
// A PNG of a grasp database: three orthographic projections of the object
// frame (top x-y, front x-z, side y-z) with the surface samples coloured by
// box, the box outlines, and the best grasps (finger outlines, contacts and
// the approach from the pre-grasp pose).

#include <filesystem>
#include <string>

#include "grasp_db/badgr/box_decomposition.h"
#include "runtime/grasp/grasp_set.h"
#include "runtime/grasp/wsg50_geometry.h"

namespace kg {

// Draws the `top` best grasps of `grasps` over `decomposition` and writes a
// PNG. Throws kg::InputError naming the file when it cannot be written.
void DrawGraspFigure(const BoxDecomposition& decomposition, const GraspSet& grasps,
                     const Wsg50Geometry& gripper, int top, const std::string& title,
                     const std::filesystem::path& png);

}  // namespace kg
