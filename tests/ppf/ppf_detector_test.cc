#include "runtime/ppf/detector.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "learn/ppf/ppf_model_builder.h"
#include "tests/ppf/test_shapes.h"

namespace kg {
namespace {

SceneSurflets ToScene(const Surflets& s) {
  SceneSurflets out;
  for (Eigen::Index i = 0; i < s.size(); ++i) out.push_back(s.points.col(i).cast<float>(), s.normals.col(i).cast<float>());
  return out;
}

// A camera at the scene origin looking at an object about 0.6 m away.
Pose ObjectPose(double yaw, double tilt, const Eigen::Vector3d& t) {
  const Eigen::Matrix3d R = AxisAngle(Eigen::Vector3d::UnitX(), -M_PI / 2 - tilt) * AxisAngle(Eigen::Vector3d::UnitZ(), yaw);
  return MakePose(R, t);
}

double AxisError(const Pose& a, const Pose& b) { return AngleBetween(a.linear().col(2), b.linear().col(2)); }

class CylinderDetection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mesh_ = new TriangleMesh(testing::MakeFrustum(0.03, 0.042, 0.10));
    PpfBuildOptions o;
    sym_ = std::make_shared<const PpfModel>(BuildPpfModel(*mesh_, Symmetry::kContinuousZ, "can", o).model);
    o.mode = PpfMode::kDrost;
    drost_ = std::make_shared<const PpfModel>(BuildPpfModel(*mesh_, Symmetry::kContinuousZ, "can", o).model);
  }
  static void TearDownTestSuite() { delete mesh_; }
  static TriangleMesh* mesh_;
  static std::shared_ptr<const PpfModel> sym_, drost_;
};
TriangleMesh* CylinderDetection::mesh_ = nullptr;
std::shared_ptr<const PpfModel> CylinderDetection::sym_, CylinderDetection::drost_;

TEST_F(CylinderDetection, Report) {
  std::printf("sym: rows %d entries %zu of %lld discarded %.3f\n", sym_->num_rows(), sym_->table().entries().size(),
              (long long)sym_->stats().pairs_total, sym_->stats().discarded_fraction());
  std::printf("drost: rows %d entries %zu\n", drost_->num_rows(), drost_->table().entries().size());
  for (int trial = 0; trial < 5; ++trial) {
    const Pose X_SO = ObjectPose(0.7 * trial, 0.3 + 0.1 * trial, Eigen::Vector3d(0.02 * trial, 0.05, 0.6));
    const Eigen::Vector3d eye_O = X_SO.inverse().translation();
    const SceneSurflets scene = ToScene(testing::VisibleSurflets(*mesh_, eye_O, X_SO, 8000, trial));
    for (const auto& model : {sym_, drost_}) {
      DetectorOptions opt;
      for (bool refine : {false, true}) {
        opt.refine = refine;
        Detector det({model}, opt);
        DetectorWorkspace ws;
        const DetectionResult r = det.Detect(scene, ws);
        ASSERT_FALSE(r.detections.empty());
        const Detection& d = r.detections[0];
        std::printf("trial %d %s refine %d |S| %d axis %.2f deg t %.2f mm score %.2f votes %.0f  vote %.2f cl %.2f ref %.2f ms pairs %lld matches %lld\n",
                    trial, std::string(ToString(model->mode())).c_str(), refine, scene.size(),
                    AxisError(d.X_SO, X_SO) * 180 / M_PI, 1000 * (d.X_SO.translation() - X_SO.translation()).norm(),
                    d.score, d.votes, r.timings.vote_ms, r.timings.cluster_ms, r.timings.refine_ms,
                    (long long)r.vote.pairs, (long long)r.vote.matches);
      }
    }
  }
}

}  // namespace
}  // namespace kg
