// Perception on real sensor clouds (../shared/data/real/clouds, PCL's test
// data; skipped when absent): the stereo mug on its table named mug and
// upright, no other cluster given a shipped object's name; the Kinect milk
// carton found with a model built from a separate real view of it, within
// the reference pose's tolerance, and no other cluster called milk (a
// partial-view model is a nearly flat patch: the other boxes and the bottle
// of that scene score 0.42-0.52 against it).

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "learn/ppf/ppf_model_builder.h"
#include "models/kitchenware.h"
#include "runtime/cloud_io/point_cloud_file.h"
#include "runtime/perception/cloud_detection.h"
#include "runtime/ppf/scene_surflets.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

fs::path CloudsDir() { return testing::SharedDir() / "data" / "real" / "clouds"; }

std::vector<std::shared_ptr<const PpfModel>> ShippedModels() {
  std::vector<std::shared_ptr<const PpfModel>> models;
  for (const std::string& name : KitchenwareNames()) {
    const KitchenObject k = MakeKitchenObject(name);
    models.push_back(
        std::make_shared<const PpfModel>(BuildPpfModel(k.mesh, k.symmetry, name).model));
  }
  return models;
}

Surflets Subsampled(const PointCloud& cloud, double step) {
  ScenePrepOptions o;
  o.sampling_step = step;
  o.max_points = 100000;
  ScenePrepWorkspace ws;
  SceneSurflets s;
  PrepareSceneSurflets(cloud, nullptr, o, ws, &s);
  Surflets out;
  out.resize(s.size());
  for (int i = 0; i < s.size(); ++i) {
    out.points.col(i) = s.point(i).cast<double>();
    out.normals.col(i) = s.normal(i).cast<double>();
  }
  return out;
}

// A PPF model of the carton from a real partial view (no mesh of it exists).
std::shared_ptr<const PpfModel> MilkModel(const PointCloud& view) {
  double diameter = 0;
  std::vector<Eigen::Vector3f> valid;
  for (Eigen::Index i = 0; i < view.size(); ++i)
    if (view.valid(i)) valid.push_back(view.points.col(i));
  const std::size_t stride = std::max<std::size_t>(1, valid.size() / 800);
  for (std::size_t i = 0; i < valid.size(); i += stride)
    for (std::size_t j = i + stride; j < valid.size(); j += stride)
      diameter = std::max(diameter, static_cast<double>((valid[i] - valid[j]).norm()));
  const PpfBuildOptions o;
  return std::make_shared<const PpfModel>(
      BuildPpfModelFromSurflets(Subsampled(view, o.sampling_step_rel * diameter),
                                Subsampled(view, o.refine_step_rel * diameter), diameter,
                                Symmetry::kNone, "milk", o)
          .model);
}

TEST(RealCloudsTest, StereoMugIsAnUprightMugAndNothingElseIsNamed) {
  const fs::path file = CloudsDir() / "table_scene_mug_stereo_textured.pcd";
  if (!fs::exists(file)) GTEST_SKIP() << "no real clouds in " << CloudsDir().string();
  CloudDetectionOptions o;
  o.source = file.string();
  const CloudDetection r = DetectCloud(ShippedModels(), SegmentCloud(ReadPointCloud(file), o), o);
  ASSERT_EQ(r.table.status, TableTopStatus::kOk);
  int mugs = 0, named = 0;
  for (const ClusterDetection& c : r.clusters) {
    const ClusterInterpretation& ci = c.interpretation;
    if (!ci.known) continue;
    ++named;
    if (ci.object != "mug") continue;
    ++mugs;
    EXPECT_LT(AngleBetween(ci.X_SO.linear().col(2), r.table.normal.cast<double>()),
              10.0 * M_PI / 180.0);
  }
  EXPECT_EQ(mugs, 1);
  EXPECT_EQ(named, 1);
}

TEST(RealCloudsTest, KinectMilkCartonFoundWithAModelFromARealView) {
  const fs::path scene_file = CloudsDir() / "milk_cartoon_all_small_clorox.pcd";
  const fs::path view_file = CloudsDir() / "milk_model_view.pcd";
  const fs::path pose_file = CloudsDir() / "milk_reference_pose.txt";
  if (!fs::exists(scene_file) || !fs::exists(view_file) || !fs::exists(pose_file))
    GTEST_SKIP() << "no real clouds in " << CloudsDir().string();
  std::ifstream in(pose_file);
  std::vector<double> v;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    for (double x; row >> x;) v.push_back(x);
  }
  ASSERT_EQ(v.size(), 16u);
  Eigen::Matrix3d R;
  R << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Pose X_ref =
      MakePose(svd.matrixU() * svd.matrixV().transpose(), Eigen::Vector3d(v[3], v[7], v[11]));

  std::vector<std::shared_ptr<const PpfModel>> models = ShippedModels();
  models.push_back(MilkModel(ReadPointCloud(view_file)));
  const PpfModel& milk = *models.back();
  CloudDetectionOptions o;
  o.source = scene_file.string();
  const CloudDetection r = DetectCloud(models, SegmentCloud(ReadPointCloud(scene_file), o), o);
  int within = 0, named_milk = 0;
  for (const ClusterDetection& c : r.clusters) {
    if (c.interpretation.object != "milk") continue;
    ++named_milk;
    double add = 0;
    const Eigen::Matrix3Xf& P = milk.refine_points();
    for (Eigen::Index i = 0; i < P.cols(); ++i) {
      const Eigen::Vector3d p = P.col(i).cast<double>();
      add += (c.interpretation.X_SO * p - X_ref * p).norm();
    }
    add /= static_cast<double>(P.cols());
    within += add < 0.1 * milk.diameter() ? 1 : 0;
  }
  EXPECT_EQ(within, 1);
  EXPECT_EQ(named_milk, 1);
}

}  // namespace
}  // namespace kg
