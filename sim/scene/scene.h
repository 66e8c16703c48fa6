#pragma once
// A scene: the table, the objects on it and where the camera and the arm
// stand. Camera and physics share one scene (the camera renders the meshes
// at the poses physics holds). Scene files are JSON (see scene_io.h).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "runtime/geometry/collision_geometry.h"
#include "runtime/geometry/pose.h"
#include "runtime/geometry/symmetry.h"

namespace kg {

struct SceneObject {
  std::string name;              // object name, e.g. "mug"; its bundle is <bundle_dir>/<name>.h5
  Pose X_WO = Pose::Identity();  // object pose in the world
  // Filled when the scene is loaded against a bundle folder.
  CollisionGeometry geometry;
  Symmetry symmetry = Symmetry::kNone;
};

struct Table {
  double height = 0.75;                                // top surface z, metres
  Eigen::Vector2d centre = Eigen::Vector2d(0.6, 0.0);  // x, y of the top's centre, metres
  Eigen::Vector2d size = Eigen::Vector2d(1.0, 1.2);    // extent along x, y, metres
  double thickness = 0.04;                             // metres
};

// Arm base pose in the world of a scene: at the world origin, on the table
// top's height (the arm stands on the table's near end, the table ahead
// along +x).
inline Pose DefaultArmBase(const Table& table = Table()) {
  return Translation(Eigen::Vector3d(0.0, 0.0, table.height));
}

struct Scene {
  Table table;
  std::vector<SceneObject> objects;
  Pose X_WC = Pose::Identity();  // camera optical frame in the world
  Pose X_WB = DefaultArmBase();  // arm base in the world
  unsigned seed = 0;             // seed of the camera noise for this scene
};

}  // namespace kg
