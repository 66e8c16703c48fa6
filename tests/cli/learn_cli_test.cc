// `kgrasp learn seds` and `kgrasp learn verify` end to end: a model and its
// picture are written, verification passes (exit 0); bad input fails with a
// clear message and no output file; an uncertified model fails (exit 1).

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "runtime/bundle/bundle_sections.h"
#include "runtime/bundle/bundle_writer.h"
#include "runtime/dynamics/seds_model.h"
#include "tests/testing/cli_run.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

using testing::CliResult;
using testing::RunCli;

// Four 2-D demos spiralling into (1, 2), positions only (velocities are
// differentiated by the reader).
void WriteSpiralDemos(const std::filesystem::path& file) {
  std::ofstream out(file);
  out << "demo,t,x,y\n";
  for (int m = 0; m < 4; ++m) {
    const double a0 = 0.5 + 1.4 * m;
    for (int i = 0; i < 150; ++i) {
      const double t = 0.02 * i;
      const double r = 3.0 * std::exp(-t);
      const double a = a0 + 1.5 * (1 - std::exp(-t));
      out << m << "," << t << "," << 1 + r * std::cos(a) << "," << 2 + r * std::sin(a) << "\n";
    }
  }
}

TEST(LearnCliTest, LearnsWritesAndVerifiesAModel) {
  const auto dir = testing::FreshTempDir("learn_cli");
  WriteSpiralDemos(dir / "spiral.csv");
  const auto model = dir / "spiral.h5";
  const CliResult learn = RunCli(
      "learn seds --demos " + (dir / "spiral.csv").string() + " -K 3 -o " + model.string(), dir);
  ASSERT_EQ(learn.exit_code, 0) << learn.out << learn.err;
  EXPECT_TRUE(std::filesystem::exists(model));
  EXPECT_TRUE(std::filesystem::exists(dir / "spiral.png"));
  EXPECT_NE(learn.out.find("SEDS: K = 3"), std::string::npos) << learn.out;
  EXPECT_NE(learn.err.find("velocities differentiated"), std::string::npos) << learn.err;
  const CliResult verify = RunCli("learn verify " + model.string(), dir);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  EXPECT_NE(verify.out.find("all models verified"), std::string::npos) << verify.out;
  for (const char* check : {"(a) PASS", "(b) PASS", "(c) PASS", "(d) PASS"}) {
    EXPECT_NE(verify.out.find(check), std::string::npos) << verify.out;
  }
}

TEST(LearnCliTest, BadInputGivesAClearErrorAndNoModel) {
  const auto dir = testing::FreshTempDir("learn_cli_bad");
  std::ofstream(dir / "bad.csv") << "demo,t,x,y\n0,0,1,1\n0,0.1,oops,1\n0,0.2,1,1\n";
  const auto model = dir / "bad.h5";
  const CliResult r = RunCli(
      "learn seds --demos " + (dir / "bad.csv").string() + " -K 2 -o " + model.string(), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a number"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(model));
  const CliResult missing = RunCli("learn verify " + (dir / "none.h5").string(), dir);
  EXPECT_EQ(missing.exit_code, 1);
}

TEST(LearnCliTest, VerifyFailsAnUncertifiedModel) {
  const auto dir = testing::FreshTempDir("learn_cli_unstable");
  const auto file = dir / "unstable.h5";
  {
    BundleMeta meta;
    meta.name = "unstable";
    BundleWriter w(file, meta);
    h5::Group g = w.CreateSection(kSedsSection);
    GaussianMixture gm;
    gm.priors = Eigen::VectorXd::Ones(1);
    gm.means = Eigen::MatrixXd::Zero(2, 1);
    gm.covariances = {Eigen::MatrixXd::Identity(2, 2)};
    WriteGaussianMixture(g, gm);
    g.SetAttr("kind", "seds");
    g.SetAttr("dim", std::int64_t{2});
    g.SetAttr("num_components", std::int64_t{1});
    g.SetAttr("margin", 0.01);
    g.SetAttr("objective", "mse");
    Eigen::MatrixXd A(2, 2);
    A << 0.3, 0, 0, -1;  // expands along x
    g.WriteMatrix<double>("A", A);
    g.WriteVector<double>("target", {0.0, 0.0});
    g.WriteVector<double>("data_min", {-1.0, -1.0});
    g.WriteVector<double>("data_max", {1.0, 1.0});
    g.WriteMatrix<double>("demo_starts", Eigen::MatrixXd::Ones(1, 2));
    w.Commit();
  }
  const CliResult r = RunCli("learn verify " + file.string() + " --max-time 5", dir);
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("(a) FAIL"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("VERIFICATION FAILED"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace kg
