// The turned-over path of the shared perception decision: a frustum
// symmetric about z stands on the simulated table; its only hypothesis is
// the pose upside down (standing on its top, as the votes give a can nearly
// alike at both ends). The pose turned over about the model's centre is
// refined, verified and wins, upright on the table; without a table there
// is no turning over.

#include "runtime/perception/cluster_interpretation.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/segmentation/table_top_segmenter.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

class ClusterInterpretationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    PpfBuildOptions o;
    o.sampling_step_rel = 0.06;
    model_ = std::make_shared<const PpfModel>(
        BuildPpfModel(testing::MakeFrustum(0.03, 0.036, 0.11), Symmetry::kContinuousZ, "tin", o)
            .model);
    Scene scene;
    scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
    SceneObject object;
    object.name = "tin";
    object.geometry.mesh = testing::MakeFrustum(0.03, 0.036, 0.11);
    object.X_WO = Translation(
        Eigen::Vector3d(scene.table.centre.x(), scene.table.centre.y(), scene.table.height));
    scene.objects.push_back(object);
    SimCamera camera(scene, SimCameraOptions{});
    camera.Capture(cloud_);
    X_CO_ = scene.X_WC.inverse() * object.X_WO;
    const TableTopResult t = SegmentTableTop(cloud_);
    ASSERT_EQ(t.clusters.size(), 1u);
    cluster_ = t.clusters[0];
    table_ = Eigen::Hyperplane<float, 3>(t.normal, t.offset);
  }

  std::shared_ptr<const PpfModel> model_;
  PointCloud cloud_;
  Pose X_CO_;
  std::vector<int> cluster_;
  Eigen::Hyperplane<float, 3> table_;
};

TEST_F(ClusterInterpretationTest, APoseOnItsTopIsTurnedOverAndWins) {
  DetectorOptions o;
  o.suppress_overlaps = false;
  const Detector detector({model_}, o);
  DetectorWorkspace ws;
  DetectionResult hypotheses = detector.Detect(cloud_, &cluster_, ws);  // prepares ws.scene
  ASSERT_FALSE(hypotheses.detections.empty());
  // The one hypothesis: the true pose turned over about the model's centre.
  const Eigen::Vector3d c_O = detector.centre_O(0).cast<double>();
  const Pose X_OF = Translation(c_O) *
                    MakePose(AxisAngle(Eigen::Vector3d::UnitX(), M_PI), Eigen::Vector3d::Zero()) *
                    Translation(-c_O);
  Detection upside_down = hypotheses.detections.front();
  upside_down.X_SO = X_CO_ * X_OF;
  hypotheses.detections = {upside_down};
  const Eigen::Vector3d n = table_.normal().cast<double>();
  ASSERT_GT(AngleBetween(upside_down.X_SO.linear().col(2), n), 170.0 * M_PI / 180.0);

  const ClusterInterpretation ci =
      InterpretCluster(detector, hypotheses, cloud_, cluster_, Eigen::Vector3f::Zero(), table_,
                       InterpretationOptions{}, ws);
  EXPECT_TRUE(ci.turned_over);
  EXPECT_TRUE(ci.known) << ci.verification.score;
  EXPECT_EQ(ci.object, "tin");
  EXPECT_TRUE(ci.snapped);
  EXPECT_LT(AngleBetween(ci.X_SO.linear().col(2), n), 1e-6);
  EXPECT_LT((ci.X_SO.translation() - X_CO_.translation()).norm(), 0.01);

  // Without a table nothing is turned over: the pose stays on its top.
  const ClusterInterpretation no_table =
      InterpretCluster(detector, hypotheses, cloud_, cluster_, Eigen::Vector3f::Zero(),
                       std::nullopt, InterpretationOptions{}, ws);
  EXPECT_FALSE(no_table.turned_over);
  EXPECT_GT(AngleBetween(no_table.X_SO.linear().col(2), n), 170.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace kg
