#include "sim/scene/object_ahead_scene.h"

#include "runtime/common/error.h"
#include "sim/scene/camera_placement.h"

namespace kg {

Scene ObjectAheadScene(const std::string& name, double distance) {
  KG_CHECK_ARG(!name.empty(), "name: empty");
  Scene scene;
  const Eigen::Vector2d d = TableDirection(scene.table, scene.X_WB);
  const Eigen::Vector2d p =
      scene.X_WB.translation().head<2>() + distance * d;  // world x, y on the table top
  const Eigen::Vector2d from_centre = (p - scene.table.centre).cwiseAbs();
  KG_CHECK_ARG(distance > 0 && from_centre.x() <= 0.5 * scene.table.size.x() &&
                   from_centre.y() <= 0.5 * scene.table.size.y(),
               "distance: ", distance, " m ahead of the arm is off the table");
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  SceneObject object;
  object.name = name;
  object.X_WO = Translation(Eigen::Vector3d(p.x(), p.y(), scene.table.height));
  scene.objects.push_back(object);
  return scene;
}

}  // namespace kg
