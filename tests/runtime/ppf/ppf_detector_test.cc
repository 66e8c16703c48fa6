#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "learn/ppf/ppf_model_builder.h"
#include "runtime/common/error.h"
#include "runtime/ppf/detector.h"
#include "tests/testing/ppf_simd_levels.h"
#include "tests/testing/ppf_test_shapes.h"

namespace kg {
namespace {

SceneSurflets ToScene(const Surflets& s) {
  SceneSurflets out;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    out.push_back(s.points.col(i).cast<float>(), s.normals.col(i).cast<float>());
  }
  return out;
}

void Append(SceneSurflets* scene, const SceneSurflets& more) {
  for (int i = 0; i < more.size(); ++i) scene->push_back(more.point(i), more.normal(i));
}

// An object pose about 0.6 m in front of a camera at the scene origin,
// tilted towards it like an object on a table seen from above.
Pose ObjectPose(double yaw, double tilt, const Eigen::Vector3d& t) {
  return MakePose(AxisAngle(Eigen::Vector3d::UnitX(), -M_PI / 2 - tilt) *
                      AxisAngle(Eigen::Vector3d::UnitZ(), yaw),
                  t);
}

// What the camera at the origin sees of `mesh` at X_SO.
SceneSurflets View(const TriangleMesh& mesh, const Pose& X_SO, unsigned seed, int samples = 6000) {
  return ToScene(testing::VisibleSurflets(mesh, X_SO.inverse().translation(), X_SO, samples, seed));
}

double AxisDeg(const Pose& a, const Pose& b) {
  return AngleBetween(a.linear().col(2), b.linear().col(2)) * 180.0 / M_PI;
}
double RotationDeg(const Pose& a, const Pose& b) {
  return RotationAngle(a.linear(), b.linear()) * 180.0 / M_PI;
}
double Distance(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }

class PpfDetection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    frustum_ = new TriangleMesh(testing::MakeFrustum(0.03, 0.042, 0.10));
    prism_ = new TriangleMesh(testing::MakeIrregularPrism());
    PpfBuildOptions o;
    o.sampling_step_rel = 0.06;  // small models keep the tests fast
    pruned_ = std::make_shared<const PpfModel>(
        BuildPpfModel(*frustum_, Symmetry::kContinuousZ, "frustum", o).model);
    o.mode = PpfMode::kDrost;
    full_ = std::make_shared<const PpfModel>(
        BuildPpfModel(*frustum_, Symmetry::kContinuousZ, "frustum", o).model);
    o.mode.reset();
    prism_model_ =
        std::make_shared<const PpfModel>(BuildPpfModel(*prism_, Symmetry::kNone, "prism", o).model);
  }
  static void TearDownTestSuite() {
    delete frustum_;
    delete prism_;
    pruned_.reset(), full_.reset(), prism_model_.reset();
  }
  static TriangleMesh* frustum_;
  static TriangleMesh* prism_;
  static std::shared_ptr<const PpfModel> pruned_, full_, prism_model_;
};
TriangleMesh* PpfDetection::frustum_ = nullptr;
TriangleMesh* PpfDetection::prism_ = nullptr;
std::shared_ptr<const PpfModel> PpfDetection::pruned_, PpfDetection::full_,
    PpfDetection::prism_model_;

// Noiseless scenes: the vote pose is exact up to the discretisation (half
// an alpha bin of rotation, a distance step of translation), the refined
// pose exact up to the surface sampling.
// The same detections, bit for bit, in the same order.
void ExpectSameDetections(const DetectionResult& r, const DetectionResult& expected) {
  ASSERT_EQ(r.detections.size(), expected.detections.size());
  for (std::size_t k = 0; k < r.detections.size(); ++k) {
    const Detection& a = r.detections[k];
    const Detection& b = expected.detections[k];
    EXPECT_EQ(a.model_index, b.model_index) << k;
    EXPECT_EQ(std::memcmp(a.X_SO.matrix().data(), b.X_SO.matrix().data(), 16 * sizeof(double)), 0)
        << k;
    EXPECT_EQ(a.score, b.score) << k;
    EXPECT_EQ(a.votes, b.votes) << k;
    EXPECT_EQ(a.refined, b.refined) << k;
  }
}

TEST_F(PpfDetection, RecoversKnownPosesOnNoiselessScenes) {
  for (const auto& model : {pruned_, full_, prism_model_}) {
    const bool symmetric = model->symmetry() == Symmetry::kContinuousZ;
    const TriangleMesh& mesh = symmetric ? *frustum_ : *prism_;
    const double half_bin_deg = 180.0 / model->quantisation().num_alpha_bins;
    for (int trial = 0; trial < 4; ++trial) {
      const Pose X_SO = ObjectPose(1.3 * trial + 0.2, 0.25 + 0.1 * trial,
                                   Eigen::Vector3d(0.03 * trial - 0.04, 0.02, 0.6));
      const SceneSurflets scene = View(mesh, X_SO, 10 + trial);
      for (bool refine : {false, true}) {
        DetectorOptions opt;
        opt.refine = refine;
        const Detector det({model}, opt);
        DetectorWorkspace ws;
        const DetectionResult r = det.Detect(scene, ws);
        ASSERT_FALSE(r.detections.empty()) << model->name() << " trial " << trial;
        const Detection& d = r.detections[0];
        EXPECT_EQ(d.object, model->name());
        const double rot = symmetric ? AxisDeg(d.X_SO, X_SO) : RotationDeg(d.X_SO, X_SO);
        const double t = Distance(d.X_SO, X_SO);
        SCOPED_TRACE(std::string(ToString(model->mode())) + " trial " + std::to_string(trial) +
                     (refine ? " refined" : " vote"));
        if (refine) {
          EXPECT_TRUE(d.refined);
          EXPECT_LT(rot, 1.0);
          EXPECT_LT(t, 0.0015);
          EXPECT_GT(d.score, 0.8);
        } else {
          EXPECT_LT(rot, half_bin_deg);
          EXPECT_LT(t, model->quantisation().distance_step);
        }
      }
    }
  }
}

// Per reference point, the peak of the pruned model's accumulator gives the
// same pose (up to the yaw about the symmetry axis and the discretisation)
// as the peak of the full model's.
TEST_F(PpfDetection, PrunedModelGivesTheSamePeakPosesAsTheFullOne) {
  const Pose X_SO = ObjectPose(0.4, 0.35, Eigen::Vector3d(0.01, 0.03, 0.6));
  const SceneSurflets scene = View(*frustum_, X_SO, 3);
  PpfVoteOptions vo;
  vo.reference_fraction = 0.1;
  vo.max_references = 0;  // the fraction, however large the scene
  PpfVoteWorkspace ws;
  std::vector<PoseHypothesis> pruned, full;
  const PpfVoteStats sp = VotePoses(*pruned_, scene, vo, ws, &pruned);
  const PpfVoteStats sf = VotePoses(*full_, scene, vo, ws, &full);
  ASSERT_EQ(sp.reference_points, sf.reference_points);
  ASSERT_EQ(pruned.size(), full.size());
  ASSERT_GT(pruned.size(), 20u);
  EXPECT_LT(sp.matches * 3, sf.matches);  // the pruned model casts far fewer votes
  const double step = pruned_->quantisation().distance_step;
  const double bin_deg = 360.0 / pruned_->quantisation().num_alpha_bins;
  int same = 0, correct_full = 0;
  for (std::size_t k = 0; k < pruned.size(); ++k) {
    const Pose a = CollapseYaw(pruned[k].X_SO), b = CollapseYaw(full[k].X_SO);
    const bool full_ok = AxisDeg(b, X_SO) < bin_deg && Distance(b, X_SO) < 2 * step;
    correct_full += full_ok ? 1 : 0;
    if (full_ok && AxisDeg(a, b) < bin_deg && Distance(a, b) < 2 * step) ++same;
  }
  EXPECT_GT(correct_full, static_cast<int>(0.8 * pruned.size()));
  EXPECT_GE(same, static_cast<int>(0.9 * correct_full));
}

TEST_F(PpfDetection, FindsSeveralInstancesOfSeveralModels) {
  const Pose A = ObjectPose(0.3, 0.3, Eigen::Vector3d(-0.15, 0.02, 0.65));
  const Pose B = ObjectPose(2.0, 0.3, Eigen::Vector3d(0.0, 0.02, 0.65));
  const Pose C =
      MakePose(AxisAngle(Eigen::Vector3d(1, 2, 3), 1.1), Eigen::Vector3d(0.15, 0.0, 0.62));
  SceneSurflets scene = View(*frustum_, A, 1);
  Append(&scene, View(*frustum_, B, 2));
  Append(&scene, View(*prism_, C, 3));
  DetectorOptions opt;
  opt.vote.reference_fraction = 0.1;
  opt.vote.max_references = 0;  // the fraction, however large the scene
  opt.clusters_scored = 8;
  opt.clusters_refined = 8;
  const Detector det({pruned_, prism_model_}, opt);
  DetectorWorkspace ws;
  const DetectionResult r = det.Detect(scene, ws);
  ASSERT_GE(r.detections.size(), 3u);
  int found_a = 0, found_b = 0, found_c = 0;
  for (const Detection& d : r.detections) {
    if (d.object == "frustum" && AxisDeg(d.X_SO, A) < 1 && Distance(d.X_SO, A) < 0.002) ++found_a;
    if (d.object == "frustum" && AxisDeg(d.X_SO, B) < 1 && Distance(d.X_SO, B) < 0.002) ++found_b;
    if (d.object == "prism" && RotationDeg(d.X_SO, C) < 1 && Distance(d.X_SO, C) < 0.002) ++found_c;
  }
  EXPECT_EQ(found_a, 1);
  EXPECT_EQ(found_b, 1);
  EXPECT_EQ(found_c, 1);
}

class PpfDetectionAtLevel : public testing::PpfSimdLevelTest<PpfDetection> {};

// At every kernel level the detector finds what it finds at the scalar
// level, bit for bit: two objects of two models, votes and ICP.
TEST_P(PpfDetectionAtLevel, DetectionsEqualTheScalarOnesBitForBit) {
  SceneSurflets scene =
      View(*frustum_, ObjectPose(0.3, 0.3, Eigen::Vector3d(-0.15, 0.02, 0.65)), 1, 3000);
  Append(&scene,
         View(*prism_,
              MakePose(AxisAngle(Eigen::Vector3d(1, 2, 3), 1.1), Eigen::Vector3d(0.15, 0.0, 0.62)),
              3, 3000));
  DetectorOptions opt;
  opt.vote.simd = PpfSimdLevel::kScalar;
  DetectorWorkspace ws;
  const DetectionResult expected = Detector({pruned_, prism_model_}, opt).Detect(scene, ws);
  opt.vote.simd = GetParam();
  const DetectionResult r = Detector({pruned_, prism_model_}, opt).Detect(scene, ws);
  EXPECT_EQ(r.vote.pairs, expected.vote.pairs);
  EXPECT_EQ(r.vote.hits, expected.vote.hits);
  EXPECT_EQ(r.vote.matches, expected.vote.matches);
  ASSERT_GE(expected.detections.size(), 2u);
  ExpectSameDetections(r, expected);
}

// The vote's threads also score and refine the clusters: the detections
// on three threads are the one-thread ones, bit for bit.
TEST_F(PpfDetection, DetectionsDoNotDependOnTheThreads) {
  SceneSurflets scene =
      View(*frustum_, ObjectPose(0.3, 0.3, Eigen::Vector3d(-0.15, 0.02, 0.65)), 1, 3000);
  Append(&scene,
         View(*prism_,
              MakePose(AxisAngle(Eigen::Vector3d(1, 2, 3), 1.1), Eigen::Vector3d(0.15, 0.0, 0.62)),
              3, 3000));
  DetectorOptions opt;
  opt.clusters_scored = 6;
  opt.clusters_refined = 3;
  DetectorWorkspace ws;
  const DetectionResult expected = Detector({pruned_, prism_model_}, opt).Detect(scene, ws);
  opt.vote.threads = 3;
  DetectorWorkspace ws3;
  const DetectionResult r = Detector({pruned_, prism_model_}, opt).Detect(scene, ws3);
  ASSERT_GE(expected.detections.size(), 2u);
  ExpectSameDetections(r, expected);
}

INSTANTIATE_TEST_SUITE_P(Levels, PpfDetectionAtLevel, testing::AllPpfSimdLevels(),
                         testing::PpfSimdLevelName);

// The size gate: a scene larger than a model (x 1.25 + 1 cm) is not matched
// against it; a scene larger than every model (several objects) is matched
// against all of them.
TEST_F(PpfDetection, SizeGateSkipsModelsSmallerThanTheScene) {
  PpfBuildOptions o;
  o.sampling_step_rel = 0.06;
  const TriangleMesh big_mesh = testing::MakeFrustum(0.09, 0.126, 0.30);
  const auto big = std::make_shared<const PpfModel>(
      BuildPpfModel(big_mesh, Symmetry::kContinuousZ, "big", o).model);
  ASSERT_GT(big->diameter(), 1.25 * pruned_->diameter() + 0.01);
  const Detector det({pruned_, big});
  DetectorWorkspace ws;

  const Pose X_big = ObjectPose(0.4, 0.5, Eigen::Vector3d(0.0, 0.05, 0.9));
  const DetectionResult r_big = det.Detect(View(big_mesh, X_big, 5), ws);
  EXPECT_EQ(r_big.models_tried, 1);
  EXPECT_GT(r_big.scene_extent, 1.25 * pruned_->diameter() + 0.01);
  ASSERT_FALSE(r_big.detections.empty());
  EXPECT_EQ(r_big.detections.front().object, "big");

  const Pose X_small = ObjectPose(0.4, 0.5, Eigen::Vector3d(0.0, 0.02, 0.65));
  const DetectionResult r_small = det.Detect(View(*frustum_, X_small, 6), ws);
  EXPECT_EQ(r_small.models_tried, 2);
  ASSERT_FALSE(r_small.detections.empty());
  EXPECT_EQ(r_small.detections.front().object, "frustum");

  SceneSurflets spread = View(big_mesh, X_big, 7);
  Append(&spread, View(big_mesh, ObjectPose(0.4, 0.5, Eigen::Vector3d(0.5, 0.05, 0.9)), 8));
  EXPECT_EQ(det.Detect(spread, ws).models_tried, 2)
      << "no model is as large as two big objects apart";

  DetectorOptions off;
  off.size_gate_rel = 0;
  EXPECT_EQ(Detector({pruned_, big}, off).Detect(View(big_mesh, X_big, 5), ws).models_tried, 2);
}

// Evaluate scores a pose the votes did not propose as detections are scored:
// the true pose of the frustum, turned over about the model centre, or shifted
// well off the object.
TEST_F(PpfDetection, EvaluateScoresAndRefinesAGivenPose) {
  const Pose X_SO = ObjectPose(0.7, 0.4, Eigen::Vector3d(0.01, 0.02, 0.6));
  const SceneSurflets scene = View(*frustum_, X_SO, 21);
  const Detector det({pruned_});
  DetectorWorkspace ws;
  const DetectionResult r = det.Detect(scene, ws);
  ASSERT_FALSE(r.detections.empty());

  // Started 1 cm and 3 deg off, ICP brings it back onto the object.
  const Pose start =
      X_SO * MakePose(AxisAngle(Eigen::Vector3d::UnitX(), 0.05), Eigen::Vector3d(0.01, 0.0, 0.0));
  const Detection near = det.Evaluate(0, start, scene, ws);
  EXPECT_EQ(near.object, "frustum");
  EXPECT_TRUE(near.refined);
  EXPECT_LT(AxisDeg(near.X_SO, X_SO), 1.0);
  EXPECT_LT(Distance(near.X_SO, X_SO), 0.0015);
  EXPECT_NEAR(near.score, r.detections[0].score, 0.05);

  // The frustum turned over (narrow end where the wide one is) explains less.
  const Eigen::Vector3d c = det.centre_O(0).cast<double>();
  const Pose flip = Translation(c) *
                    MakePose(AxisAngle(Eigen::Vector3d::UnitX(), M_PI), Eigen::Vector3d::Zero()) *
                    Translation(-c);
  DetectorOptions vote_pose;
  vote_pose.refine = false;
  const Detector unrefined({pruned_}, vote_pose);
  unrefined.Detect(scene, ws);
  EXPECT_LT(unrefined.Evaluate(0, X_SO * flip, scene, ws).score, 0.9 * r.detections[0].score);
  EXPECT_LT(
      unrefined.Evaluate(0, Translation(Eigen::Vector3d(0.3, 0.0, 0.0)) * X_SO, scene, ws).score,
      0.05);

  EXPECT_THROW(det.Evaluate(1, X_SO, scene, ws), ArgumentError);
  EXPECT_THROW(det.Evaluate(-1, X_SO, scene, ws), ArgumentError);
}

TEST_F(PpfDetection, EmptyAndTinyScenesGiveNoDetections) {
  const Detector det({pruned_});
  DetectorWorkspace ws;
  EXPECT_TRUE(det.Detect(SceneSurflets{}, ws).detections.empty());
  PointCloud nan_cloud;
  nan_cloud.points = Eigen::Matrix3Xf::Constant(3, 100, std::nanf(""));
  nan_cloud.width = 10;
  nan_cloud.height = 10;
  EXPECT_TRUE(det.Detect(nan_cloud, nullptr, ws).detections.empty());
}

TEST_F(PpfDetection, RejectsBadArguments) {
  EXPECT_THROW(Detector({}), ArgumentError);
  EXPECT_THROW(Detector({nullptr}), ArgumentError);
  DetectorOptions bad;
  bad.vote.reference_fraction = 0;
  EXPECT_THROW(Detector({pruned_}, bad), ArgumentError);
  bad = DetectorOptions();
  bad.clusters_refined = bad.clusters_scored + 1;
  EXPECT_THROW(Detector({pruned_}, bad), ArgumentError);
}

}  // namespace
}  // namespace kg
