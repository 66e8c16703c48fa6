#include "runtime/ppf/pose_clustering.h"

#include <gtest/gtest.h>

#include "runtime/common/error.h"

namespace kg {
namespace {

TEST(PoseClustering, CollapseYawKeepsAxisAndTranslation) {
  const Pose X =
      MakePose(AxisAngle(Eigen::Vector3d(1, 2, 0.5), 0.9), Eigen::Vector3d(0.1, -0.2, 0.7));
  for (double yaw : {0.0, 1.0, 2.5, -2.0}) {
    const Pose Y = X * MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), yaw), Eigen::Vector3d::Zero());
    const Pose a = CollapseYaw(X), b = CollapseYaw(Y);
    EXPECT_LT((a.matrix() - b.matrix()).norm(), 1e-9) << yaw;  // yaw-free: the same pose
    EXPECT_LT((a.linear().col(2) - X.linear().col(2)).norm(), 1e-12);
    EXPECT_EQ(a.translation(), X.translation());
  }
}

TEST(PoseClustering, GroupsNearbyPosesAndSumsVotes) {
  const Pose A = MakePose(AxisAngle(Eigen::Vector3d::UnitX(), 0.3), Eigen::Vector3d(0, 0, 0.6));
  const Pose B = MakePose(AxisAngle(Eigen::Vector3d::UnitY(), 1.5), Eigen::Vector3d(0.2, 0, 0.6));
  std::vector<PoseHypothesis> hyps;
  for (int k = 0; k < 5; ++k) {
    const Pose jitter =
        MakePose(AxisAngle(Eigen::Vector3d(1, k, 2), 0.02), Eigen::Vector3d(0.001 * k, 0, 0));
    hyps.push_back({A * jitter, 10.0});
    // A rotated about its own z axis: the same pose for a symmetric object.
    hyps.push_back(
        {A * MakePose(AxisAngle(Eigen::Vector3d::UnitZ(), 0.8 * k + 0.5), Eigen::Vector3d::Zero()),
         4.0});
  }
  hyps.push_back({B, 30.0});
  PoseClusteringOptions o;
  o.max_translation = 0.01;
  std::vector<PoseHypothesis> copy = hyps;
  std::vector<PoseCluster> sym, asym;
  ClusterPoses(copy, Symmetry::kContinuousZ, o, &sym);
  ASSERT_EQ(sym.size(), 2u);
  EXPECT_DOUBLE_EQ(sym[0].votes, 70.0);  // all of A, yaw ignored
  EXPECT_EQ(sym[0].size, 10);
  EXPECT_LT(AngleBetween(sym[0].X_SO.linear().col(2), A.linear().col(2)), 0.03);
  EXPECT_DOUBLE_EQ(sym[1].votes, 30.0);
  ClusterPoses(hyps, Symmetry::kNone, o, &asym);
  ASSERT_GE(asym.size(), 3u);
  EXPECT_DOUBLE_EQ(asym[0].votes, 50.0);  // the jittered copies of A
  EXPECT_DOUBLE_EQ(asym[1].votes, 30.0);
  o.max_translation = 0;
  EXPECT_THROW(ClusterPoses(hyps, Symmetry::kNone, o, &asym), ArgumentError);
}

}  // namespace
}  // namespace kg
