#include "bench/sim/scene_frames.h"

#include <gtest/gtest.h>

#include <vector>

#include "models/kitchenware.h"
#include "runtime/common/error.h"
#include "sim/scene/camera_placement.h"

namespace kg {
namespace {

// A soda can in the middle of the default camera's view.
Scene CanScene() {
  Scene scene;
  scene.X_WB = DefaultArmBase(scene.table);
  SceneObject can;
  can.name = "soda_can";
  const KitchenObject k = MakeKitchenObject("soda_can");
  can.geometry = k.collision();
  can.symmetry = k.symmetry;
  can.X_WO = Translation(Eigen::Vector3d(0.55, 0.0, scene.table.height));
  scene.objects.push_back(can);
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  return scene;
}

TEST(SceneFramesTest, CountsTheReturnsOfEverySource) {
  const Scene scene = CanScene();
  SimCameraOptions options;
  options.noise.enabled = false;
  SimCamera camera(scene, options);
  std::vector<int> done;
  const SceneFrames f = CaptureSceneFrames(camera, 2, [&](int d, int total) {
    EXPECT_EQ(total, 2);
    done.push_back(d);
  });
  EXPECT_EQ(done, (std::vector<int>{1, 2}));
  ASSERT_EQ(f.labels.size(), static_cast<size_t>(f.cloud.width) * f.cloud.height);
  ASSERT_EQ(f.object_points.size(), 1u);
  EXPECT_GT(f.object_points[0], 100);
  EXPECT_GT(f.table_points, f.object_points[0]);
  EXPECT_EQ(f.table_points + f.object_points[0], camera.last_capture().valid_points);
  EXPECT_LE(f.min_wall_ms, f.median_wall_ms);
  EXPECT_LE(f.min_cpu_ms, f.median_cpu_ms);
  EXPECT_GT(f.median_wall_ms, 0.0);
}

TEST(SceneFramesTest, DrawsAFrame) {
  const Scene scene = CanScene();
  SimCamera camera(scene);
  const SceneFrames f = CaptureSceneFrames(camera, 1);
  EXPECT_EQ(SceneFrameFigure(f.cloud, f.labels, scene).EncodePng().substr(1, 3), "PNG");
  EXPECT_THROW(SceneFrameFigure(f.cloud, std::vector<int>(10, 0), scene), ArgumentError);
}

TEST(SceneFramesTest, NoFramesIsAnError) {
  const Scene scene = CanScene();
  SimCamera camera(scene);
  EXPECT_THROW(CaptureSceneFrames(camera, 0), ArgumentError);
}

}  // namespace
}  // namespace kg
