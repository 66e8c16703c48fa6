// LPV-DS learning end to end: on demonstrations of a non-normal system
// (|x| grows at first, so no SEDS model with V = |x|^2 can follow them) the
// learned P lets LPV-DS fit them, and the model is verified; on a LASA shape
// (skipped without ../shared/data/lasa) the learned model passes every
// stability check and its demo-start rollouts converge; cross-validation
// reports its candidates; bad options and too little data are errors.

#include "learn/lpvds/lpvds_learner.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "learn/demos_io/demo_csv.h"
#include "learn/seds/ds_metrics.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"
#include "runtime/dynamics/seds_ds.h"
#include "runtime/dynamics/stability_verification.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// Demos of xdot = A x with A = [-1 6; 0 -1] from starts on the unit circle.
std::vector<Demo> NonNormalDemos(int count, std::uint64_t seed) {
  Eigen::Matrix2d A;
  A << -1, 6, 0, -1;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  std::vector<Demo> demos;
  for (int m = 0; m < count; ++m) {
    const double a = angle(rng);
    Eigen::Vector2d x(std::cos(a), std::sin(a));
    const int N = 500;
    Demo d;
    d.id = m;
    d.t.resize(N);
    d.x.resize(2, N);
    d.xdot.resize(2, N);
    for (int n = 0; n < N; ++n) {
      d.t(n) = 0.01 * n;
      d.x.col(n) = x;
      d.xdot.col(n) = A * x;
      x += 0.01 * A * x;
    }
    demos.push_back(d);
  }
  return demos;
}

double MeanRmse(const SedsModel& m, const std::vector<Demo>& demos) {
  const SedsDs ds(m);
  double sum = 0;
  for (const Demo& d : demos) sum += VelocityRmse(ds, d.x, d.xdot);
  return sum / static_cast<double>(demos.size());
}

VerificationOptions FastVerification() {
  VerificationOptions vo;
  vo.grid_points = 5000;
  vo.random_points = 5000;
  return vo;
}

TEST(LpvDsLearnerTest, ALearnedLyapunovMatrixFitsWhatSedsCannot) {
  const std::vector<Demo> train = NonNormalDemos(6, 1), test = NonNormalDemos(4, 2);
  LpvDsOptions o;
  o.seds.num_components = 2;
  o.clusterings = {LpvDsClustering::kDirection};
  const LpvDsResult lpv = LearnLpvDs(train, Eigen::Vector2d::Zero(), o);
  EXPECT_EQ(lpv.model.kind, "lpvds");
  EXPECT_FALSE(lpv.model.lyapunov.isIdentity(1e-3)) << lpv.model.lyapunov;
  EXPECT_GT(lpv.summary.lyapunov.ascending_identity, 0.05);
  std::string error;
  EXPECT_TRUE(PassesEigenvalueCheck(lpv.model, &error)) << error;
  const VerificationReport report = VerifyStability(lpv.model, FastVerification());
  EXPECT_TRUE(report.passed()) << report.Text();

  o.learn_lyapunov = false;
  const LpvDsResult identity = LearnLpvDs(train, Eigen::Vector2d::Zero(), o);
  EXPECT_TRUE(identity.model.LyapunovMatrix().isIdentity(0));
  const double speed = 2.0;  // order of the demos' mean speed
  EXPECT_LT(MeanRmse(lpv.model, test), 0.05 * speed) << lpv.summary.BriefReport();
  EXPECT_LT(MeanRmse(lpv.model, test), 0.5 * MeanRmse(identity.model, test))
      << lpv.summary.BriefReport() << "\n"
      << identity.summary.BriefReport();
}

TEST(LpvDsLearnerTest, ChoosesKAndClusteringByCrossValidationAndReportsThem) {
  LpvDsOptions o;
  o.seds.k_min = 1;
  o.seds.k_max = 3;
  const LpvDsResult r = LearnLpvDs(NonNormalDemos(4, 3), Eigen::Vector2d::Zero(), o);
  ASSERT_EQ(r.summary.cv_k.size(), 6u);
  EXPECT_EQ(r.summary.cv_clustering.size(), 6u);
  EXPECT_EQ(r.summary.cv_rmse.size(), 6u);
  EXPECT_EQ(r.summary.cv_folds, 4);
  EXPECT_GE(r.summary.num_components, 1);
  EXPECT_LE(r.summary.num_components, 3);
  EXPECT_NE(r.summary.BriefReport().find("LPV-DS: K = "), std::string::npos);
  o.seds.cv.score = DsCvScore::kRollout;
  const LpvDsResult rr = LearnLpvDs(NonNormalDemos(4, 3), Eigen::Vector2d::Zero(), o);
  EXPECT_EQ(rr.summary.cv_dtw.size(), 6u);
  o.seds.cv.score = DsCvScore::kFloor;
  const LpvDsResult rf = LearnLpvDs(NonNormalDemos(4, 3), Eigen::Vector2d::Zero(), o);
  EXPECT_EQ(rf.summary.cv_dtw.size(), 6u);
  EXPECT_GT(rf.summary.cv_floor, 0);
}

TEST(LpvDsLearnerTest, LearnsAVerifiedModelOfALasaShape) {
  const auto lasa = testing::LasaDirOrEmpty();
  if (lasa.empty()) GTEST_SKIP() << "../shared/data/lasa is absent";
  DemoCsvOptions csv;
  csv.target_frame = TargetFrame::kNone;
  const DemoSet set = ReadDemoCsv(lasa / "Sshape.csv", csv);
  LpvDsOptions o;
  o.seds.num_components = 6;
  o.seds.subsample.points_per_demo = 100;
  o.clusterings = {LpvDsClustering::kDirection};
  const LpvDsResult r =
      LearnLpvDs(SelectDemos(set.demos, {0, 1, 2, 3}), Eigen::Vector2d::Zero(), o);
  std::string error;
  EXPECT_TRUE(PassesEigenvalueCheck(r.model, &error)) << error;
  const VerificationReport report = VerifyStability(r.model, FastVerification());
  EXPECT_TRUE(report.passed()) << report.Text();
  const SedsDs ds(r.model);
  RolloutOptions ro;
  ro.tolerance = 0.1;  // dataset units (mm)
  ro.max_time = 100;
  for (const Demo& d : set.demos) EXPECT_TRUE(RolloutDs(ds, d.x.col(0), ro).converged) << d.id;
}

TEST(LpvDsLearnerTest, RejectsBadOptionsAndTooLittleData) {
  const std::vector<Demo> demos = NonNormalDemos(3, 4);
  LpvDsOptions o;
  o.clusterings.clear();
  EXPECT_THROW(LearnLpvDs(demos, Eigen::Vector2d::Zero(), o), ArgumentError);
  o = LpvDsOptions();
  o.seds.relative_margin = -1;
  EXPECT_THROW(LearnLpvDs(demos, Eigen::Vector2d::Zero(), o), ArgumentError);
  o = LpvDsOptions();
  o.lyapunov.min_eigenvalue_fraction = 2;
  EXPECT_THROW(LearnLpvDs(demos, Eigen::Vector2d::Zero(), o), ArgumentError);
  o = LpvDsOptions();
  EXPECT_THROW(LearnLpvDs({demos[0]}, Eigen::Vector2d::Zero(), o), ArgumentError);
  EXPECT_THROW(LearnLpvDs(demos, Eigen::Vector3d::Zero(), o), ArgumentError);
  EXPECT_THROW(LearnLpvDs({}, Eigen::Vector2d::Zero(), o), ArgumentError);
  EXPECT_THROW(ParseLpvDsClustering("kmeans"), ArgumentError);
  EXPECT_THROW(ParseDsCvScore("dtw"), ArgumentError);
}

}  // namespace
}  // namespace kg
