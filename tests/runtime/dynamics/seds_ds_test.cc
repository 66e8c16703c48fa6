// Runtime evaluation of SEDS models: log-domain gating, f(x*) = 0, no
// allocation per evaluation, rollouts, bundle round trip and the refusal of
// models that fail the eigenvalue check.

#include "runtime/dynamics/seds_ds.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/ds_rollout.h"
#include "runtime/dynamics/gaussian_gating.h"
#include "tests/testing/allocation_counter.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// A 2-D model of three components, each A_k stable with a rotation.
SedsModel ThreeComponentModel() {
  SedsModel m;
  m.gating.priors = Eigen::Vector3d(0.2, 0.5, 0.3);
  m.gating.means.resize(2, 3);
  m.gating.means << -10, 0, 5, 3, -4, 8;
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix2d S;
    S << 4 + k, 0.5, 0.5, 2;
    m.gating.covariances.push_back(S);
    Eigen::Matrix2d A;
    A << -1 - 0.2 * k, 0.7, -0.7, -0.5;
    m.A.push_back(A);
  }
  m.target = Eigen::Vector2d(1.0, -2.0);
  m.margin = 0.1;
  m.data_min = Eigen::Vector2d(-15, -8);
  m.data_max = Eigen::Vector2d(10, 12);
  m.demo_starts = Eigen::Matrix2d::Identity() * 9;
  return m;
}

TEST(GaussianGatingTest, WeightsSumToOneAndMatchTheDirectFormula) {
  const SedsModel m = ThreeComponentModel();
  const GaussianGating gating(m.gating);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Vector2d x(u(rng), u(rng));
    double h[3];
    const double log_p = gating.Weights(x.data(), h);
    Eigen::Vector3d direct;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix2d& S = m.gating.covariances[k];
      const Eigen::Vector2d d = x - m.gating.means.col(k);
      direct(k) = m.gating.priors(k) * std::exp(-0.5 * d.dot(S.inverse() * d)) /
                  (2 * M_PI * std::sqrt(S.determinant()));
    }
    EXPECT_NEAR(h[0] + h[1] + h[2], 1.0, 1e-12);
    EXPECT_NEAR(log_p, std::log(direct.sum()), 1e-9);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(h[k], direct(k) / direct.sum(), 1e-9);
  }
}

TEST(GaussianGatingTest, FarFromTheDataTheWeightsStayDefined) {
  const GaussianGating gating(ThreeComponentModel().gating);
  for (double r : {1e3, 1e6, 1e9}) {
    const Eigen::Vector2d x(r, -0.5 * r);
    double h[3];
    const double log_p = gating.Weights(x.data(), h);
    EXPECT_TRUE(std::isfinite(log_p));
    EXPECT_LT(log_p, -100);  // every density underflows in linear terms
    EXPECT_NEAR(h[0] + h[1] + h[2], 1.0, 1e-12);
    for (double w : h) EXPECT_TRUE(std::isfinite(w));
  }
}

TEST(SedsDsTest, VanishesAtTheTargetAndDecreasesTheLyapunovFunction) {
  const SedsDs ds(ThreeComponentModel());
  const Eigen::VectorXd f0 = ds.Velocity(ds.model().target);
  EXPECT_EQ(f0.norm(), 0.0);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-100, 100);
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector2d x(u(rng), u(rng));
    const Eigen::VectorXd e = x - ds.model().target;
    EXPECT_LT(e.dot(ds.Velocity(Eigen::VectorXd(x))), -0.1 * e.squaredNorm() * 0.99);
  }
}

TEST(SedsDsTest, VelocityDoesNotAllocate) {
  const SedsDs ds(ThreeComponentModel());
  double x[2] = {3.0, 4.0}, v[2];
  const std::size_t before = testing::ThreadAllocations();
  for (int i = 0; i < 1000; ++i) {
    ds.Velocity(x, v);
    x[0] += 1e-3 * v[0];
    x[1] += 1e-3 * v[1];
  }
  EXPECT_EQ(testing::ThreadAllocations() - before, 0u);
}

TEST(SedsDsTest, RejectsAModelThatFailsTheEigenvalueCheck) {
  SedsModel m = ThreeComponentModel();
  m.A[1] << 0.2, 0, 0, -1;  // A + A^T has eigenvalue +0.4
  EXPECT_THROW(SedsDs{m}, ArgumentError);
  EXPECT_NO_THROW(SedsDs(m, /*require_certified=*/false));
  std::string error;
  EXPECT_FALSE(PassesEigenvalueCheck(m, &error));
  EXPECT_NE(error.find("component 1"), std::string::npos) << error;
}

TEST(DsRolloutTest, ConvergesFromFarAndStopsAtTheTimeLimit) {
  const SedsDs ds(ThreeComponentModel());
  RolloutOptions o;
  o.dt = 0.01;
  o.tolerance = 1e-3;
  o.max_time = 200;
  const Rollout r = RolloutDs(ds, Eigen::Vector2d(50, -60), o);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.final_distance, 1e-3);
  EXPECT_EQ(r.positions.cols(), r.steps + 1);
  EXPECT_TRUE(r.positions.col(0).isApprox(Eigen::Vector2d(50, -60)));
  o.max_time = 0.5;
  const Rollout short_run = RolloutDs(ds, Eigen::Vector2d(50, -60), o);
  EXPECT_FALSE(short_run.converged);
  EXPECT_EQ(short_run.steps, 50);
  EXPECT_NEAR(short_run.duration, 0.5, 1e-12);
  o.dt = -1;
  EXPECT_THROW(RolloutDs(ds, Eigen::Vector2d(1, 1), o), ArgumentError);
}

TEST(SedsModelIoTest, RoundTripsBitExactAndRefusesUncertifiedModels) {
  const auto dir = testing::FreshTempDir("seds_io");
  const SedsModel m = ThreeComponentModel();
  {
    BundleMeta meta;
    meta.name = "test";
    BundleWriter w(dir / "m.h5", meta);
    h5::Group g = w.CreateSection(kSedsSection);
    WriteSedsModel(g, m);
    w.Commit();
  }
  const BundleReader reader(dir / "m.h5");
  const SedsModel back = ReadSedsModel(reader.Section(kSedsSection));
  EXPECT_EQ(back.margin, m.margin);
  EXPECT_EQ(back.target, m.target);
  EXPECT_EQ(back.gating.priors, m.gating.priors);
  EXPECT_EQ(back.gating.means, m.gating.means);
  EXPECT_EQ(back.demo_starts, m.demo_starts);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(back.A[k], m.A[k]);
    EXPECT_EQ(back.gating.covariances[k], m.gating.covariances[k]);
  }

  SedsModel bad = m;
  bad.A[2] << -1, 0, 0, 0.3;
  {
    BundleMeta meta;
    meta.name = "test";
    BundleWriter w(dir / "bad.h5", meta);
    h5::Group g = w.CreateSection(kSedsSection);
    EXPECT_THROW(WriteSedsModel(g, bad), ArgumentError);
    // Write it anyway, dataset by dataset, as a corrupt or tampered file would be.
    WriteSedsModel(g, m);
    Eigen::MatrixXd A(6, 2);
    for (int k = 0; k < 3; ++k) A.middleRows(2 * k, 2) = bad.A[k];
    h5::Group g2 = w.CreateSection("tampered");
    WriteGaussianMixture(g2, m.gating);
    g2.SetAttr("kind", "seds");
    g2.SetAttr("dim", std::int64_t{2});
    g2.SetAttr("num_components", std::int64_t{3});
    g2.SetAttr("margin", m.margin);
    g2.SetAttr("objective", "mse");
    g2.WriteMatrix<double>("A", A);
    g2.WriteVector<double>("target", {1.0, -2.0});
    g2.WriteVector<double>("data_min", {-15, -8});
    g2.WriteVector<double>("data_max", {10, 12});
    g2.WriteMatrix<double>("demo_starts", m.demo_starts.transpose());
    w.Commit();
  }
  const BundleReader bad_reader(dir / "bad.h5");
  try {
    ReadSedsModel(bad_reader.Section("tampered"));
    FAIL() << "an uncertified model was loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("refusing"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.h5:/tampered"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ReadSedsModel(bad_reader.Section("tampered"), /*require_certified=*/false));
}

}  // namespace
}  // namespace kg
