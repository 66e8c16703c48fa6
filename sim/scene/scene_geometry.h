#pragma once
// Filling a scene's objects from their model bundles: <bundle_dir>/<name>.h5
// gives each object its collision geometry (/collision section: mesh and
// convex pieces) and its symmetry (/meta).

#include <filesystem>
#include <string>

#include "runtime/geometry/collision_geometry.h"
#include "runtime/geometry/symmetry.h"
#include "sim/scene/scene.h"

namespace kg {

// What a scene needs of one object's bundle.
struct ObjectGeometry {
  CollisionGeometry geometry;  // object frame, metres
  Symmetry symmetry = Symmetry::kNone;
};

// Reads <bundle_dir>/<name>.h5. Throws kg::InputError naming the file when it
// is missing, is not a valid bundle, has no /collision section or an empty
// mesh, or holds another object (meta name != name).
ObjectGeometry LoadObjectGeometry(const std::filesystem::path& bundle_dir, const std::string& name);

// Sets geometry and symmetry of every object in `scene` (each bundle is read
// once, however often its object appears). Errors as LoadObjectGeometry, with
// the object's index in the message.
void LoadSceneGeometry(Scene& scene, const std::filesystem::path& bundle_dir);

}  // namespace kg
