// LPV-DS models in the runtime: a model stable for a learned P but not for
// P = I passes check (a) and the verification as "lpvds" and fails both as
// "seds"; the bundle round trip keeps P; a group of an unknown layout
// version, a P that is not positive definite or a P on a "seds" model is
// refused.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/common/error.h"
#include "runtime/dynamics/seds_ds.h"
#include "runtime/dynamics/seds_model.h"
#include "runtime/dynamics/stability_verification.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

// A_true = [-1 6; 0 -1] is Hurwitz, but A + A^T has the eigenvalue 4: |x|
// grows along some trajectories. P solves A^T P + P A = -I.
Eigen::Matrix2d NonNormalA() {
  Eigen::Matrix2d A;
  A << -1, 6, 0, -1;
  return A;
}

Eigen::Matrix2d LyapunovOf(const Eigen::Matrix2d& A) {
  // vec(A^T P + P A) = (I kron A^T + A^T kron I) vec(P) = -vec(I).
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      M.block<2, 2>(2 * j, 2 * i) += (i == j ? 1.0 : 0.0) * A.transpose();
      M.block<2, 2>(2 * j, 2 * i) += A(i, j) * Eigen::Matrix2d::Identity();
    }
  }
  const Eigen::Vector4d p = M.lu().solve(-Eigen::Vector4d(1, 0, 0, 1));
  Eigen::Matrix2d P = Eigen::Map<const Eigen::Matrix2d>(p.data());
  P = 0.5 * (P + P.transpose());
  return P / Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues()(1);
}

SedsModel LpvModel() {
  SedsModel m;
  m.kind = "lpvds";
  m.gating.priors = Eigen::Vector2d(0.4, 0.6);
  m.gating.means.resize(2, 2);
  m.gating.means << -1, 1, 0.5, -0.5;
  m.gating.covariances = {Eigen::Matrix2d::Identity(), 0.5 * Eigen::Matrix2d::Identity()};
  m.A = {NonNormalA(), 0.8 * NonNormalA()};
  m.lyapunov = LyapunovOf(NonNormalA());
  m.target = Eigen::Vector2d(0.2, -0.1);
  m.margin = 0.01;
  m.data_min = Eigen::Vector2d(-2, -2);
  m.data_max = Eigen::Vector2d(2, 2);
  m.demo_starts = Eigen::Matrix2d::Identity();
  return m;
}

TEST(LpvDsModelTest, StableForItsLyapunovMatrixAndNotForTheIdentity) {
  const SedsModel m = LpvModel();
  std::string error;
  ASSERT_TRUE(IsValid(m, &error)) << error;
  EXPECT_GT(MaxEigenvalueOfSymmetricPart(m.A[0]), 0);
  EXPECT_LT(MaxLyapunovEigenvalue(m.A[0], m.lyapunov), -m.margin);
  EXPECT_TRUE(PassesEigenvalueCheck(m, &error)) << error;
  VerificationOptions vo;
  vo.grid_points = 4000;
  vo.random_points = 4000;
  const VerificationReport report = VerifyStability(m, vo);
  EXPECT_TRUE(report.passed()) << report.Text();
  EXPECT_NO_THROW(SedsDs{m});

  SedsModel as_seds = m;
  as_seds.kind = "seds";
  as_seds.lyapunov.resize(0, 0);
  EXPECT_FALSE(PassesEigenvalueCheck(as_seds, &error));
  EXPECT_NE(error.find("A^T P + P A"), std::string::npos) << error;
  const VerificationReport seds_report = VerifyStability(as_seds, vo);
  EXPECT_FALSE(seds_report.checks[0].passed);
  EXPECT_FALSE(seds_report.checks[2].passed) << "|x - x*|^2 grows somewhere along this field";
  EXPECT_THROW(SedsDs{as_seds}, ArgumentError);
}

TEST(LpvDsModelTest, RejectsABadLyapunovMatrix) {
  std::string error;
  SedsModel m = LpvModel();
  m.lyapunov << 1, 0, 0, -0.1;
  EXPECT_FALSE(IsValid(m, &error));
  EXPECT_NE(error.find("positive definite"), std::string::npos) << error;
  m = LpvModel();
  m.lyapunov(0, 1) += 0.1;
  EXPECT_FALSE(IsValid(m, &error));
  EXPECT_NE(error.find("symmetric"), std::string::npos) << error;
  m = LpvModel();
  m.lyapunov = Eigen::Matrix3d::Identity();
  EXPECT_FALSE(IsValid(m, &error));
  m = LpvModel();
  m.kind = "seds";
  EXPECT_FALSE(IsValid(m, &error));
  EXPECT_NE(error.find("P = I"), std::string::npos) << error;
  m = LpvModel();
  m.kind = "gmr";
  EXPECT_FALSE(IsValid(m, &error));
}

TEST(LpvDsModelTest, RoundTripsPAndRefusesAnUnknownLayoutVersion) {
  const auto dir = testing::FreshTempDir("lpvds_io");
  const SedsModel m = LpvModel();
  {
    BundleMeta meta;
    meta.name = "test";
    BundleWriter w(dir / "m.h5", meta);
    h5::Group g = w.CreateSection(kSedsSection);
    WriteSedsModel(g, m);
    h5::Group g2 = w.CreateSection("future");
    WriteSedsModel(g2, m);
    g2.SetAttr("lpvds_version", std::int64_t{kLpvDsVersion + 1});
    w.Commit();
  }
  const BundleReader reader(dir / "m.h5");
  const SedsModel back = ReadSedsModel(reader.Section(kSedsSection));
  EXPECT_EQ(back.kind, "lpvds");
  EXPECT_EQ(back.lyapunov, m.lyapunov);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(back.A[k], m.A[k]);
  try {
    ReadSedsModel(reader.Section("future"));
    FAIL() << "a group of an unknown layout was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lpvds_version"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("m.h5:/future"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace kg
