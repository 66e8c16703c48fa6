#pragma once
// The objects of `kgrasp bench ppf`: the shipped kitchenware (all symmetric
// about z) plus one object without rotational symmetry made here, an
// L-shaped block, so that Drost mode and the ADD criterion are exercised.

#include <string>
#include <vector>

#include "runtime/geometry/symmetry.h"
#include "runtime/geometry/triangle_mesh.h"

namespace kg {

struct BenchObject {
  std::string name;
  TriangleMesh mesh;  // closed, outward, object frame (z up, standing on z = 0), metres
  Symmetry symmetry = Symmetry::kNone;
};

// A closed L-shaped prism: arms of 12 and 9 cm, 4 cm wide, 7.5 cm tall.
// Unequal arms, so no rotation maps it onto itself; a clearly non-square
// arm cross-section, so a 90 degree roll about an arm does not fit a partial
// view either. Origin on its bottom face near the centre of its footprint.
TriangleMesh MakeLBlock();

// The shipped kitchenware (KitchenwareNames order) followed by "l_block".
std::vector<BenchObject> BenchObjects();

}  // namespace kg
