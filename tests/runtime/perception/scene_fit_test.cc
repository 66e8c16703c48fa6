// Scene fit: a frustum on the simulated table, fitted with its own model at
// the true pose, shifted, sunk into the table, with a taller model and with
// a narrower one.

#include "runtime/perception/scene_fit.h"

#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/common/error.h"
#include "runtime/segmentation/table_top_segmenter.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

class SceneFitTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PpfBuildOptions o;
    o.sampling_step_rel = 0.06;
    frustum_ = new PpfModel(
        BuildPpfModel(testing::MakeFrustum(0.03, 0.042, 0.10), Symmetry::kContinuousZ, "frustum", o)
            .model);
    tall_ = new PpfModel(
        BuildPpfModel(testing::MakeFrustum(0.03, 0.042, 0.15), Symmetry::kContinuousZ, "tall", o)
            .model);
    narrow_ = new PpfModel(
        BuildPpfModel(testing::MakeFrustum(0.021, 0.029, 0.10), Symmetry::kContinuousZ, "narrow", o)
            .model);
    Scene scene;
    scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
    SceneObject object;
    object.name = "frustum";
    object.geometry.mesh = testing::MakeFrustum(0.03, 0.042, 0.10);
    object.X_WO = Translation(
        Eigen::Vector3d(scene.table.centre.x(), scene.table.centre.y(), scene.table.height));
    scene.objects.push_back(object);
    SimCamera camera(scene, SimCameraOptions{});
    cloud_ = new PointCloud;
    camera.Capture(*cloud_);
    X_CO_ = new Pose(scene.X_WC.inverse() * object.X_WO);
    const TableTopResult t = SegmentTableTop(*cloud_);
    ASSERT_EQ(t.clusters.size(), 1u);
    cluster_ = new std::vector<int>(t.clusters[0]);
    table_ = new Eigen::Hyperplane<float, 3>(t.normal, t.offset);
  }
  static void TearDownTestSuite() {
    delete frustum_;
    delete tall_;
    delete narrow_;
    delete cloud_;
    delete X_CO_;
    delete cluster_;
    delete table_;
  }
  static SceneFitter Fitter() {
    return SceneFitter(*cloud_, *cluster_, Eigen::Vector3f::Zero(), *table_, 0.2);
  }
  static PpfModel *frustum_, *tall_, *narrow_;
  static PointCloud* cloud_;
  static Pose* X_CO_;
  static std::vector<int>* cluster_;
  static Eigen::Hyperplane<float, 3>* table_;
};
PpfModel* SceneFitTest::frustum_ = nullptr;
PpfModel* SceneFitTest::tall_ = nullptr;
PpfModel* SceneFitTest::narrow_ = nullptr;
PointCloud* SceneFitTest::cloud_ = nullptr;
Pose* SceneFitTest::X_CO_ = nullptr;
std::vector<int>* SceneFitTest::cluster_ = nullptr;
Eigen::Hyperplane<float, 3>* SceneFitTest::table_ = nullptr;

TEST_F(SceneFitTest, TheTruePoseExplainsTheCluster) {
  const SceneFit f = Fitter().Verify(*frustum_, *X_CO_);
  EXPECT_TRUE(f.size_ok);
  EXPECT_GT(f.support, 0.8);
  EXPECT_GT(f.explained, 0.9);
  EXPECT_LT(f.violation, 0.1);
  EXPECT_GT(f.score, 0.75);
  EXPECT_NEAR(f.model_top, 0.10, 0.005);
  EXPECT_NEAR(f.cluster_top, 0.10, 0.01);
  EXPECT_TRUE(f.extent_ok);
  EXPECT_EQ(f.sunk, 0.0);
  // The silhouette holds the cluster: 84-96 mm across, the cluster a little less.
  EXPECT_GT(f.model_extent.x(), 0.08);
  EXPECT_LE(f.cluster_extent.x(), f.model_extent.x());
  EXPECT_GT(f.cluster_extent.x(), 0.8 * f.model_extent.x());
}

TEST_F(SceneFitTest, AModelSunkIntoTheTableFailsTheSizeGate) {
  const SceneFitter fitter = Fitter();
  const Eigen::Vector3d n = table_->normal().cast<double>();
  const SceneFit f = fitter.Verify(*frustum_, Translation(-0.012 * n) * *X_CO_);
  EXPECT_GT(f.sunk, 0.01);
  EXPECT_FALSE(f.size_ok);
  EXPECT_EQ(f.score, 0.0);
  // Sinking by less than max_sink is depth noise, not a failure.
  EXPECT_TRUE(fitter.Verify(*frustum_, Translation(-0.004 * n) * *X_CO_).size_ok);
}

TEST_F(SceneFitTest, AClusterWiderThanTheModelsSilhouetteFailsTheExtentGate) {
  // 70 % as wide, as tall: the size gate passes, the extent gate does not.
  const SceneFit f = Fitter().Verify(*narrow_, *X_CO_);
  EXPECT_TRUE(f.size_ok);
  EXPECT_FALSE(f.extent_ok);
  EXPECT_GT(f.cluster_extent.x(), f.model_extent.x() * 1.1 + 0.01);
  EXPECT_EQ(f.score, 0.0);
}

TEST_F(SceneFitTest, AShiftedPoseViolatesFreeSpaceAndExplainsLess) {
  const SceneFitter fitter = Fitter();
  const double best = fitter.Verify(*frustum_, *X_CO_).score;
  const Eigen::Vector3d sideways = table_->normal().cast<double>().unitOrthogonal();
  const SceneFit f = fitter.Verify(*frustum_, Translation(0.04 * sideways) * *X_CO_);
  EXPECT_GT(f.violation, 0.2);
  EXPECT_LT(f.score, 0.5 * best);
  const Pose sunk = Translation(-0.04 * table_->normal().cast<double>()) * *X_CO_;
  EXPECT_LT(fitter.Verify(*frustum_, sunk).score, 0.7 * best);
}

TEST_F(SceneFitTest, ATallerModelFailsTheSizeGate) {
  const SceneFit f = Fitter().Verify(*tall_, *X_CO_);  // 15 cm against a 10 cm cluster
  EXPECT_FALSE(f.size_ok);
  EXPECT_EQ(f.score, 0.0);
  SceneFitOptions o;
  o.tolerance = 0;
  EXPECT_THROW(Fitter().Verify(*frustum_, *X_CO_, o), ArgumentError);
  EXPECT_THROW(SceneFitter(*cloud_, {}, Eigen::Vector3f::Zero(), std::nullopt, 0.1), ArgumentError);
}

}  // namespace
}  // namespace kg
