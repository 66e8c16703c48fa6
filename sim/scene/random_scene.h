#pragma once
// A seeded random scene generator: objects upright on the table at random
// positions and yaws inside the arm's reach, without overlaps.
//
// Each object's footprint is the disc (about its z axis) holding its mesh's
// vertices, so any yaw fits the same disc. Positions are drawn uniformly over
// the reach region: the sector of the annulus reach_min_m <= |p_xy - base_xy|
// <= reach_max_m around the arm base within max_bearing_rad of
// TableDirection(table, X_WB) (so that the default camera sees the objects),
// intersected with the table top shrunk so that the whole footprint stays
// table_margin_m inside the edges. Footprints keep
// clearance_m apart. Objects are placed in the order given, each by up to
// max_attempts draws.

#include <functional>
#include <string>
#include <vector>

#include "runtime/geometry/pose.h"
#include "sim/scene/scene.h"

namespace kg {

struct RandomSceneOptions {
  Table table;                   // the table the objects stand on
  Pose X_WB = DefaultArmBase();  // arm base in the world; centre of the reach region
  double reach_min_m = 0.45;     // inner radius of the reach annulus, metres (xy). The LWR 4
                                 // with the WSG 50 reaches straight down onto the table from
  // 0.40 m (its elbow limit) to 0.78 m (tests/scene/reach_region_test)
  double reach_max_m = 0.75;     // outer radius, metres (xy)
  double max_bearing_rad = 0.5;  // half-angle of the sector about the table direction, radians
  double table_margin_m = 0.03;  // footprint distance from the table edges, metres
  double clearance_m = 0.02;     // gap between two footprints, metres
  double yaw_min = -3.141592653589793;  // yaw range about world z, radians
  double yaw_max = 3.141592653589793;
  int max_attempts = 2000;  // draws per object before giving up
  unsigned seed = 0;        // seeds the placement and becomes scene.seed

  // False (with a reason in *error when non-null) for an empty or inverted
  // reach annulus, a bearing outside (0, pi], negative margins, an inverted yaw range or
  // max_attempts < 1.
  bool IsValid(std::string* error) const;
};

// An extra test a placement must pass, e.g. the arm's reachability of the
// object's grasps: called with the object's index and its candidate X_WO.
using PlacementFilter = std::function<bool(int index, const Pose& X_WO)>;

// Places `objects` (their name, geometry and symmetry are kept; X_WO is
// replaced) and returns the scene: options.table, options.X_WB, the default
// camera pose (DefaultCameraPose) and seed = options.seed. The same options
// give the same scene. Throws kg::ArgumentError for invalid options, an object
// without a mesh, or an object that fits nowhere in max_attempts draws (the
// message names it).
Scene GenerateRandomScene(const std::vector<SceneObject>& objects,
                          const RandomSceneOptions& options,
                          const PlacementFilter& filter = nullptr);

}  // namespace kg
