#include "bench/experiment/episode_figures.h"

#include <gtest/gtest.h>

#include "sim/scene/camera_placement.h"

namespace kg {
namespace {

TEST(EpisodeFiguresTest, DrawsTheCameraViewOfAnEpisodeWithoutDetections) {
  Scene scene;  // the table alone
  scene.X_WB = DefaultArmBase(scene.table);
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  const ModelLibrary library;
  const SimEpisodeResult result;
  EXPECT_EQ(
      EpisodeCameraFigure(scene, SimEpisodeOptions(), library, result).EncodePng().substr(1, 3),
      "PNG");
}

TEST(EpisodeFiguresTest, DrawsTheTrajectory) {
  SimEpisodeResult result;
  for (int i = 0; i < 20; ++i) {
    TrajectorySample s;
    s.t = 0.01 * i;
    s.p_WT = Eigen::Vector3d(0.5 + 0.01 * i, 0.0, 1.0 - 0.01 * i);
    s.p_WT_ref = s.p_WT + Eigen::Vector3d(0.0, 0.001, 0.0);
    result.pipeline.trajectory.push_back(s);
  }
  EXPECT_EQ(EpisodeTrajectoryFigure(result).EncodePng().substr(1, 3), "PNG");
}

}  // namespace
}  // namespace kg
