#include "sim/scene/random_scene.h"

#include <cmath>
#include <random>

#include "runtime/common/error.h"
#include "sim/scene/camera_placement.h"

namespace kg {

bool RandomSceneOptions::IsValid(std::string* error) const {
  auto fail = [error](const char* why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!(reach_min_m >= 0 && reach_max_m > reach_min_m)) {
    return fail("RandomSceneOptions: need 0 <= reach_min_m < reach_max_m");
  }
  if (!(max_bearing_rad > 0 && max_bearing_rad <= 3.141592653589793)) {
    return fail("RandomSceneOptions.max_bearing_rad must be in (0, pi]");
  }
  if (!(table_margin_m >= 0)) return fail("RandomSceneOptions.table_margin_m must be >= 0");
  if (!(clearance_m >= 0)) return fail("RandomSceneOptions.clearance_m must be >= 0");
  if (!(yaw_max >= yaw_min)) return fail("RandomSceneOptions: need yaw_min <= yaw_max");
  if (max_attempts < 1) return fail("RandomSceneOptions.max_attempts must be >= 1");
  if (!(table.size.minCoeff() > 0)) return fail("RandomSceneOptions.table.size must be positive");
  return true;
}

Scene GenerateRandomScene(const std::vector<SceneObject>& objects,
                          const RandomSceneOptions& options, const PlacementFilter& filter) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), why);
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> r2(options.reach_min_m * options.reach_min_m,
                                            options.reach_max_m * options.reach_max_m);
  std::uniform_real_distribution<double> bearing(-options.max_bearing_rad, options.max_bearing_rad);
  std::uniform_real_distribution<double> yaw(options.yaw_min, options.yaw_max);

  Scene scene;
  scene.table = options.table;
  scene.X_WB = options.X_WB;
  scene.X_WC = DefaultCameraPose(options.table, options.X_WB);
  scene.seed = options.seed;
  const Eigen::Vector2d base = options.X_WB.translation().head<2>();
  const Eigen::Vector2d forward = TableDirection(options.table, options.X_WB);
  const double forward_angle = std::atan2(forward.y(), forward.x());
  const Eigen::Vector2d half = 0.5 * options.table.size;
  std::vector<double> radii;  // footprint radius of each placed object

  for (size_t i = 0; i < objects.size(); ++i) {
    const SceneObject& o = objects[i];
    KG_CHECK_ARG(!o.geometry.mesh.empty(), "object ", i, " ('", o.name, "') has no mesh");
    const double radius = o.geometry.mesh.vertices.topRows<2>().colwise().norm().maxCoeff();
    const double bottom = o.geometry.mesh.vertices.row(2).minCoeff();
    const Eigen::Vector2d room = half.array() - radius - options.table_margin_m;
    KG_CHECK_ARG(room.minCoeff() > 0, "object ", i, " ('", o.name, "', footprint radius ", radius,
                 " m) does not fit on the table");
    bool placed = false;
    for (int attempt = 0; attempt < options.max_attempts && !placed; ++attempt) {
      const double r = std::sqrt(r2(rng)), phi = forward_angle + bearing(rng), psi = yaw(rng);
      const Eigen::Vector2d p = base + r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      if (((p - options.table.centre).cwiseAbs() - room).maxCoeff() > 0) continue;
      bool clear = true;
      for (size_t j = 0; j < scene.objects.size() && clear; ++j) {
        const double gap = (scene.objects[j].X_WO.translation().head<2>() - p).norm();
        clear = gap >= radius + radii[j] + options.clearance_m;
      }
      if (!clear) continue;
      const Pose X_WO = MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), psi),
                                 Eigen::Vector3d(p.x(), p.y(), options.table.height - bottom));
      if (filter && !filter(static_cast<int>(i), X_WO)) continue;
      SceneObject placed_object = o;
      placed_object.X_WO = X_WO;
      scene.objects.push_back(std::move(placed_object));
      radii.push_back(radius);
      placed = true;
    }
    KG_CHECK_ARG(placed, "could not place object ", i, " ('", o.name, "') in ",
                 options.max_attempts, " attempts: the reach region is too small or too crowded");
  }
  return scene;
}

}  // namespace kg
