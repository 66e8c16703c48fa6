// SegmentCloud + DetectCloud against the serial pipeline they replace
// (segmentation, then one detector workspace over the clusters in order):
// the same clusters and the same detections, bit for bit, on any number of
// threads; every cluster named right and standing; a cluster of an object
// without a model "unknown"; the units guess; clouds without a table or
// without points; units and viewpoints that make no table plausible.

#include "runtime/perception/cloud_detection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/common/error.h"
#include "sim/camera/sim_camera.h"
#include "sim/scene/camera_placement.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

class CloudDetectionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PpfBuildOptions o;
    o.sampling_step_rel = 0.06;  // small models keep the test fast
    models_ = new std::vector<std::shared_ptr<const PpfModel>>{
        std::make_shared<const PpfModel>(BuildPpfModel(testing::MakeFrustum(0.03, 0.042, 0.10),
                                                       Symmetry::kContinuousZ, "frustum", o)
                                             .model),
        std::make_shared<const PpfModel>(
            BuildPpfModel(testing::MakeIrregularPrism(), Symmetry::kNone, "prism", o).model)};
    // Two frusta and a prism on the default table, seen by the default
    // (noisy) simulated Xtion: an organised camera-frame cloud.
    Scene scene;
    scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
    const Eigen::Vector2d c = scene.table.centre;
    const std::vector<Eigen::Vector3d> spots = {
        {-0.1, -0.12, 0.3}, {-0.05, 0.12, 1.2}, {0.05, 0.0, 2.0}};
    for (std::size_t k = 0; k < spots.size(); ++k) {
      SceneObject object;
      object.name = k < 2 ? "frustum" : "prism";
      object.geometry.mesh =
          k < 2 ? testing::MakeFrustum(0.03, 0.042, 0.10) : testing::MakeIrregularPrism();
      object.X_WO =
          MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), spots[k].z()),
                   Eigen::Vector3d(c.x() + spots[k].x(), c.y() + spots[k].y(), scene.table.height));
      scene.objects.push_back(object);
    }
    SimCamera camera(scene, SimCameraOptions{});
    cloud_ = new PointCloud;
    std::vector<int> labels;
    camera.CaptureLabelled(*cloud_, labels);
  }
  static void TearDownTestSuite() {
    delete models_;
    delete cloud_;
  }
  static std::vector<std::shared_ptr<const PpfModel>>* models_;
  static PointCloud* cloud_;
};
std::vector<std::shared_ptr<const PpfModel>>* CloudDetectionTest::models_ = nullptr;
PointCloud* CloudDetectionTest::cloud_ = nullptr;

CloudDetection Detect(const std::vector<std::shared_ptr<const PpfModel>>& models,
                      const PointCloud& cloud, const CloudDetectionOptions& options = {}) {
  return DetectCloud(models, SegmentCloud(cloud, options), options);
}

void ExpectSameDetections(const DetectionResult& a, const DetectionResult& b) {
  ASSERT_EQ(a.detections.size(), b.detections.size());
  EXPECT_EQ(a.scene.kept_points, b.scene.kept_points);
  EXPECT_EQ(a.models_tried, b.models_tried);
  for (std::size_t k = 0; k < a.detections.size(); ++k) {
    EXPECT_EQ(a.detections[k].object, b.detections[k].object) << k;
    EXPECT_EQ(a.detections[k].score, b.detections[k].score) << k;
    EXPECT_EQ(a.detections[k].refined, b.detections[k].refined) << k;
    EXPECT_TRUE(a.detections[k].X_SO.matrix() == b.detections[k].X_SO.matrix()) << k;
  }
}

TEST_F(CloudDetectionTest, MatchesTheSerialPipelineOnAnyNumberOfThreads) {
  // The reference: segmentation, then the clusters in order through one
  // detector and one workspace.
  const TableTopResult table = SegmentTableTop(*cloud_);
  ASSERT_EQ(table.status, TableTopStatus::kOk);
  ASSERT_EQ(table.clusters.size(), 3u);
  DetectorOptions unsuppressed;
  unsuppressed.suppress_overlaps = false;  // one cluster is one object
  const Detector detector(*models_, unsuppressed);
  DetectorWorkspace ws;
  std::vector<DetectionResult> serial;
  for (const std::vector<int>& cluster : table.clusters)
    serial.push_back(detector.Detect(*cloud_, &cluster, ws));
  int recognised = 0;
  for (const DetectionResult& r : serial) recognised += r.detections.empty() ? 0 : 1;
  EXPECT_EQ(recognised, 3);

  for (const int threads : {1, 2, 3, 8, 0}) {
    CloudDetectionOptions o;
    o.threads = threads;
    const CloudDetection r = Detect(*models_, *cloud_, o);
    SCOPED_TRACE(threads);
    EXPECT_EQ(r.units, CloudUnit::kMetres);
    EXPECT_EQ(r.points, cloud_->size());
    EXPECT_EQ(r.table.status, TableTopStatus::kOk);
    EXPECT_EQ(r.table.normal, table.normal);
    EXPECT_EQ(r.table.offset, table.offset);
    EXPECT_TRUE(r.table.clusters.empty());
    EXPECT_GE(r.threads, 1);
    EXPECT_LE(r.threads, 3);
    if (threads > 0) {
      EXPECT_EQ(r.threads, std::min(threads, 3));
    }
    ASSERT_EQ(r.clusters.size(), 3u);
    int frusta = 0, prisms = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(r.clusters[c].indices, table.clusters[c]) << c;
      ExpectSameDetections(r.clusters[c].result, serial[c]);
      const ClusterInterpretation& ci = r.clusters[c].interpretation;
      ASSERT_TRUE(ci.known) << c << " " << ci.candidate << " " << ci.verification.score;
      frusta += ci.object == "frustum" ? 1 : 0;
      prisms += ci.object == "prism" ? 1 : 0;
      EXPECT_GT(ci.verification.score, 0.6) << c;
      if (ci.object == "frustum") {
        EXPECT_TRUE(ci.snapped) << c;
        EXPECT_LT(AngleBetween(ci.X_SO.linear().col(2), table.normal.cast<double>()), 1e-6) << c;
      }
    }
    EXPECT_EQ(frusta, 2);
    EXPECT_EQ(prisms, 1);
  }
}

// Without the prism's model its cluster is unknown: the frustum's best pose
// in it does not explain it.
TEST_F(CloudDetectionTest, AClusterNoModelExplainsIsUnknown) {
  const std::vector<std::shared_ptr<const PpfModel>> frustum_only = {(*models_)[0]};
  const CloudDetection r = Detect(frustum_only, *cloud_);
  ASSERT_EQ(r.clusters.size(), 3u);
  int unknown = 0, frusta = 0;
  for (const ClusterDetection& c : r.clusters) {
    const SceneFit& f = c.interpretation.verification;
    SCOPED_TRACE(c.interpretation.object + " score " + std::to_string(f.score) + " support " +
                 std::to_string(f.support) + " explained " + std::to_string(f.explained) + " top " +
                 std::to_string(f.model_top) + "/" + std::to_string(f.cluster_top));
    unknown += c.interpretation.object == kUnknownObject ? 1 : 0;
    frusta += c.interpretation.object == "frustum" ? 1 : 0;
  }
  EXPECT_EQ(unknown, 1);
  EXPECT_EQ(frusta, 2);
}

TEST_F(CloudDetectionTest, GuessesMillimetres) {
  PointCloud mm = *cloud_;
  mm.points *= 1000.0f;
  const CloudDetection metres = Detect(*models_, *cloud_);
  const CloudDetection guessed = Detect(*models_, mm);
  EXPECT_EQ(guessed.units, CloudUnit::kMillimetres);
  ASSERT_EQ(guessed.clusters.size(), metres.clusters.size());
  for (std::size_t c = 0; c < metres.clusters.size(); ++c) {
    const DetectionResult &a = guessed.clusters[c].result, &b = metres.clusters[c].result;
    ASSERT_FALSE(a.detections.empty());
    ASSERT_FALSE(b.detections.empty());
    EXPECT_EQ(a.detections[0].object, b.detections[0].object);
    EXPECT_LT((a.detections[0].X_SO.translation() - b.detections[0].X_SO.translation()).norm(),
              0.002);
  }
  CloudDetectionOptions told;
  told.units = CloudUnit::kMetres;  // told, not guessed: millimetres as metres span kilometres
  told.source = "scene_mm.pcd";
  try {
    SegmentCloud(mm, told);
    ADD_FAILURE() << "millimetres read as metres should be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene_mm.pcd: no table is plausible"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--units mm"), std::string::npos) << e.what();
  }
  PointCloud tiny = *cloud_;
  tiny.points *= 0.001f;  // metres read as millimetres
  EXPECT_THROW(SegmentCloud(tiny, told), InputError);
  told.units = CloudUnit::kMillimetres;
  EXPECT_EQ(Detect(*models_, mm, told).table.normal, guessed.table.normal);
}

TEST_F(CloudDetectionTest, WithoutATableTheCloudIsOneCluster) {
  CloudDetectionOptions o;
  o.segment_table = false;
  const CloudDetection r = Detect(*models_, *cloud_, o);
  EXPECT_EQ(r.table.status, TableTopStatus::kNoPlane);
  ASSERT_EQ(r.clusters.size(), 1u);
  EXPECT_EQ(static_cast<Eigen::Index>(r.clusters[0].indices.size()), CountValid(*cloud_));

  PointCloud nan = *cloud_;
  nan.points.setConstant(std::nanf(""));
  o.source = "nan.pcd";
  try {
    SegmentCloud(nan, o);
    ADD_FAILURE() << "an all-NaN cloud should be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.pcd: no valid point"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SegmentCloud(nan), InputError);
}

// The viewpoint mirrored through the table plane puts the sensor under the
// table top: the objects would be hidden by it.
TEST_F(CloudDetectionTest, AViewpointUnderTheTableIsAnError) {
  const TableTopResult table = SegmentTableTop(*cloud_);
  ASSERT_EQ(table.status, TableTopStatus::kOk);
  CloudDetectionOptions o;
  o.viewpoint = -2.0f * table.offset * table.normal;  // the origin's mirror image
  o.source = "scene.pcd";
  try {
    SegmentCloud(*cloud_, o);
    ADD_FAILURE() << "a viewpoint under the table should be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene.pcd: no table is plausible from the viewpoint"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--viewpoint"), std::string::npos) << e.what();
  }
  o.viewpoint = Eigen::Vector3f(0.05f, -0.02f, 0.0f);  // near the true origin: fine
  EXPECT_NO_THROW(SegmentCloud(*cloud_, o));
}

TEST_F(CloudDetectionTest, RejectsBadArguments) {
  CloudDetectionOptions o;
  o.threads = -1;
  EXPECT_THROW(Detect(*models_, *cloud_, o), ArgumentError);
  o = {};
  o.viewpoint.x() = std::nanf("");
  EXPECT_THROW(Detect(*models_, *cloud_, o), ArgumentError);
  o = {};
  o.detection.min_score = 2;
  EXPECT_THROW(Detect(*models_, *cloud_, o), ArgumentError);
  EXPECT_THROW(SegmentCloud(*cloud_, o), ArgumentError);
  EXPECT_THROW(Detect({}, *cloud_), ArgumentError);
  EXPECT_THROW(Detect({nullptr}, *cloud_), ArgumentError);
  PointCloud torn = *cloud_;
  torn.width = 7;
  EXPECT_THROW(SegmentCloud(torn), ArgumentError);
  EXPECT_EQ(ParseCloudUnit("mm"), CloudUnit::kMillimetres);
  EXPECT_EQ(ParseCloudUnit("inch"), std::nullopt);
  EXPECT_EQ(ToString(CloudUnit::kAuto), "auto");
}

}  // namespace
}  // namespace kg
