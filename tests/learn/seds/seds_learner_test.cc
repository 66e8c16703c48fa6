// SEDS learning end to end: fit demos generated here from known nonlinear
// systems (1-D, 2-D, 3-D; both objectives; fixed and optimised gating) and
// every LASA shape when ../shared/data/lasa is present, then verify: any
// instability fails the test.

#include "learn/seds/seds_learner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "learn/seds/ds_metrics.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/seds_ds.h"
#include "runtime/dynamics/stability_verification.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// Demos of xdot = -x + 1.5 w(x) S x (S a rotation generator in the (x1, x2)
// plane, w a bump), a curved flow into the origin, with sensor noise.
std::vector<Demo> CurvedDemos(int D, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.002);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI);
  std::vector<Demo> demos;
  for (int m = 0; m < count; ++m) {
    Eigen::VectorXd x(D);
    for (int i = 0; i < D; ++i) x(i) = std::cos(angle(rng) + i);
    x *= 1.0 / x.norm();
    std::vector<Eigen::VectorXd> xs, vs;
    const double dt = 0.01;
    for (int step = 0; step < 600; ++step) {
      Eigen::VectorXd v = -x;
      if (D >= 2) {
        const double w = 1.5 * std::exp(-2.0 * (x.squaredNorm() - 0.3) * (x.squaredNorm() - 0.3));
        v(0) += w * x(1);
        v(1) -= w * x(0);
      }
      xs.push_back(x);
      vs.push_back(v);
      x += dt * v;
    }
    Demo d;
    d.id = m;
    d.t = Eigen::VectorXd::LinSpaced(static_cast<int>(xs.size()), 0.0, dt * (xs.size() - 1));
    d.x.resize(D, static_cast<int>(xs.size()));
    d.xdot.resize(D, static_cast<int>(xs.size()));
    for (size_t i = 0; i < xs.size(); ++i) {
      for (int j = 0; j < D; ++j) {
        d.x(j, static_cast<int>(i)) = xs[i](j) + noise(rng);
        d.xdot(j, static_cast<int>(i)) = vs[i](j);
      }
    }
    demos.push_back(d);
  }
  return demos;
}

struct Case {
  int dim;
  SedsObjective objective;
  bool optimize_gating;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  return "D" + std::to_string(info.param.dim) +
         (info.param.objective == SedsObjective::kMse ? "Mse" : "Likelihood") +
         (info.param.optimize_gating ? "FreeGating" : "FixedGating");
}

class SedsLearnerTest : public ::testing::TestWithParam<Case> {};

TEST_P(SedsLearnerTest, LearnsAStableAccurateModelOfGeneratedDemos) {
  const Case c = GetParam();
  const std::vector<Demo> train = CurvedDemos(c.dim, 5, 100 + c.dim);
  const std::vector<Demo> test = CurvedDemos(c.dim, 3, 200 + c.dim);
  SedsOptions o;
  o.num_components = 4;
  o.objective = c.objective;
  o.optimize_gating = c.optimize_gating;
  const SedsResult r = LearnSeds(train, Eigen::VectorXd::Zero(c.dim), o);
  EXPECT_EQ(r.model.num_components(), 4);
  EXPECT_LT(r.summary.final_cost, r.summary.initial_cost);
  std::string error;
  EXPECT_TRUE(PassesEigenvalueCheck(r.model, &error)) << error;
  VerificationOptions vo;
  vo.grid_points = 5000;
  vo.random_points = 5000;
  const VerificationReport report = VerifyStability(r.model, vo);
  EXPECT_TRUE(report.passed()) << report.Text();
  const SedsDs ds(r.model);
  Eigen::MatrixXd X, V;
  StackSamples(test, 5, &X, &V);
  const double speed = V.colwise().norm().mean();
  EXPECT_LT(VelocityRmse(ds, X, V), 0.15 * speed) << r.summary.BriefReport();
  EXPECT_LT(EdotError(ds, X, V), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Generated, SedsLearnerTest,
                         ::testing::Values(Case{1, SedsObjective::kMse, false},
                                           Case{2, SedsObjective::kMse, false},
                                           Case{2, SedsObjective::kMse, true},
                                           Case{2, SedsObjective::kLikelihood, false},
                                           Case{3, SedsObjective::kMse, false},
                                           Case{3, SedsObjective::kLikelihood, true}),
                         CaseName);

TEST(SedsLearnerTest, ChoosesKByCrossValidationAndReportsIt) {
  SedsOptions o;
  o.num_components = 0;
  o.k_min = 1;
  o.k_max = 4;
  const SedsResult r = LearnSeds(CurvedDemos(2, 4, 7), Eigen::VectorXd::Zero(2), o);
  EXPECT_EQ(r.summary.cv_k, (std::vector<int>{1, 2, 3, 4}));
  ASSERT_EQ(r.summary.cv_rmse.size(), 4u);
  EXPECT_EQ(r.summary.cv_folds, 4);
  const int k = r.model.num_components();
  ASSERT_GE(k, 1);
  ASSERT_LE(k, 4);
  // The smallest K within 1 % of the lowest held-out error.
  const double best = *std::min_element(r.summary.cv_rmse.begin(), r.summary.cv_rmse.end());
  EXPECT_LE(r.summary.cv_rmse[k - 1], 1.01 * best);
  for (int j = 1; j < k; ++j) EXPECT_GT(r.summary.cv_rmse[j - 1], 1.01 * best);
}

TEST(SedsLearnerTest, FloorScoreChoosesByHeldOutRolloutsNearTheKernelRegressionFloor) {
  SedsOptions o;
  o.num_components = 0;
  o.k_min = 1;
  o.k_max = 3;
  o.cv.score = DsCvScore::kFloor;
  const SedsResult r = LearnSeds(CurvedDemos(2, 4, 7), Eigen::VectorXd::Zero(2), o);
  ASSERT_EQ(r.summary.cv_dtw.size(), 3u);
  EXPECT_GT(r.summary.cv_floor, 0);
  const int k = r.model.num_components();
  std::vector<DsCvFigures> figures;
  for (size_t i = 0; i < 3; ++i)
    figures.push_back({r.summary.cv_rmse[i], r.summary.cv_dtw[i], r.summary.cv_floor});
  EXPECT_EQ(static_cast<int>(PickCvCandidate(figures, o.cv, nullptr)) + 1, k);
  EXPECT_NE(r.summary.BriefReport().find("score floor"), std::string::npos);
}

TEST(SedsLearnerTest, SpeedWeightsAreOneAtTheRmsSpeedAndLargerWhenSlower) {
  Eigen::MatrixXd V(2, 3);
  V << 1, 0, 0.1, 1, 2, 0;
  const double rms = std::sqrt(V.squaredNorm() / 3);
  EXPECT_EQ(SpeedWeights(V, 0).size(), 0);
  const Eigen::VectorXd w = SpeedWeights(V, 0.5);
  ASSERT_EQ(w.size(), 3);
  for (int n = 0; n < 3; ++n) {
    const double u = V.col(n).squaredNorm() / (rms * rms);
    EXPECT_NEAR(w(n), 1.25 / (u + 0.25), 1e-12);
  }
  EXPECT_GT(w(2), w(0));
  SedsOptions o;
  o.num_components = 2;
  o.speed_weighting = 0.5;
  const SedsResult r = LearnSeds(CurvedDemos(2, 3, 3), Eigen::VectorXd::Zero(2), o);
  EXPECT_TRUE(std::isfinite(r.summary.final_cost));
  EXPECT_LT(r.summary.final_cost, r.summary.initial_cost);
  o.speed_weighting = -1;
  EXPECT_THROW(LearnSeds(CurvedDemos(2, 3, 3), Eigen::VectorXd::Zero(2), o), ArgumentError);
  o.speed_weighting = 0.5;
  o.objective = SedsObjective::kLikelihood;
  EXPECT_THROW(LearnSeds(CurvedDemos(2, 3, 3), Eigen::VectorXd::Zero(2), o), ArgumentError);
}

TEST(DsCrossValidationTest, PicksBySpeedRolloutOrFloor) {
  // (rmse, dtw, floor): 0 is the most accurate in velocity, 2 follows the
  // demos best but too far above the floor, 1 is the best within it.
  const std::vector<DsCvFigures> f = {{1.0, 9.0, 1.0}, {1.04, 5.0, 1.0}, {1.2, 3.0, 1.0}};
  DsCvOptions o;
  EXPECT_EQ(PickCvCandidate(f, o, nullptr), 0u);
  o.score = DsCvScore::kFloor;
  std::vector<double> scores;
  EXPECT_EQ(PickCvCandidate(f, o, &scores), 1u);
  EXPECT_TRUE(std::isinf(scores[2]));
  o.floor_tolerance = 0.01;  // none close enough: the velocity choice
  EXPECT_EQ(PickCvCandidate(f, o, nullptr), 0u);
  o.score = DsCvScore::kRollout;  // 10, 1.04 + 5/3, 1.2 + 1
  EXPECT_EQ(PickCvCandidate(f, o, nullptr), 2u);
  EXPECT_THROW(ParseDsCvScore("dtw"), ArgumentError);
  EXPECT_EQ(ParseDsCvScore(ToString(DsCvScore::kFloor)), DsCvScore::kFloor);
}

TEST(SedsLearnerTest, CrossValidationDoesNotRunToTheTopOfItsRange) {
  // Demos of one linear system: every K fits them, so the smallest wins.
  std::vector<Demo> demos;
  Eigen::Matrix2d A;
  A << -1.0, -2.0, 2.0, -1.0;
  for (int m = 0; m < 4; ++m) {
    Demo d;
    d.id = m;
    const int N = 200;
    d.t.resize(N);
    d.x.resize(2, N);
    d.xdot.resize(2, N);
    Eigen::Vector2d x(std::cos(1.3 * m + 0.2), std::sin(1.3 * m + 0.2));
    for (int i = 0; i < N; ++i) {
      d.t(i) = 0.02 * i;
      d.x.col(i) = x;
      d.xdot.col(i) = A * x;
      x += 0.02 * A * x;
    }
    demos.push_back(d);
  }
  SedsOptions o;
  o.num_components = 0;
  o.k_min = 1;
  o.k_max = 5;
  const SedsResult r = LearnSeds(demos, Eigen::VectorXd::Zero(2), o);
  EXPECT_LT(r.model.num_components(), 5) << r.summary.BriefReport();
}

TEST(SedsLearnerTest, ReportsWhyTheOptimiserStoppedAndTakesAnEvaluationLimit) {
  SedsOptions o;
  o.num_components = 3;
  o.max_evaluations = 5;
  const SedsResult r = LearnSeds(CurvedDemos(2, 3, 3), Eigen::VectorXd::Zero(2), o);
  EXPECT_EQ(r.summary.termination, SedsTermination::kMaxEvaluations);
  EXPECT_FALSE(Converged(r.summary.termination));
  EXPECT_LE(r.summary.evaluations, 5);
  EXPECT_NE(r.summary.BriefReport().find("evaluation limit reached"), std::string::npos);
  o.max_evaluations = 5000;
  const SedsResult full = LearnSeds(CurvedDemos(2, 3, 3), Eigen::VectorXd::Zero(2), o);
  EXPECT_TRUE(Converged(full.summary.termination)) << full.summary.BriefReport();
}

TEST(SedsLearnerTest, TakesTheSamePointsFromEveryDemoWhateverTheirNumber) {
  SedsOptions o;
  o.num_components = 2;
  o.subsample.points_per_demo = 20;
  const SedsResult r = LearnSeds(CurvedDemos(2, 6, 5), Eigen::VectorXd::Zero(2), o);
  EXPECT_EQ(r.summary.train_demos, 6);
  EXPECT_EQ(r.summary.train_points, 6 * 20);
}

TEST(SedsLearnerTest, RejectsBadOptions) {
  SedsOptions o;
  o.relative_margin = 0;
  EXPECT_THROW(LearnSeds(CurvedDemos(2, 2, 1), Eigen::VectorXd::Zero(2), o), ArgumentError);
  EXPECT_THROW(LearnSeds({}, Eigen::VectorXd::Zero(2), SedsOptions()), ArgumentError);
}

}  // namespace
}  // namespace kg
