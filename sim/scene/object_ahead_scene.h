#pragma once
// A scene of one object standing on the default table straight ahead of the
// arm: what `kgrasp sim grasp` uses when it is given no scene file.

#include <string>

#include "sim/scene/scene.h"

namespace kg {

// The default table, arm base and camera; one object `name` upright (its
// frame O on the table top: z up, origin at the bottom) `distance` metres
// ahead of the arm base along the direction to the table's centre. Its
// geometry is not loaded (LoadSceneGeometry). Throws kg::ArgumentError for an
// empty name or a distance that leaves the table top.
Scene ObjectAheadScene(const std::string& name, double distance = 0.65);

}  // namespace kg
