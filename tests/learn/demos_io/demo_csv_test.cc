// The demonstration CSV reader: columns by name, 1-6 dimensions, optional
// velocities (smoothing differentiator), target frames, and a clear error
// naming file, line and reason for every kind of bad input.

#include "learn/demos_io/demo_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "learn/demos_io/differentiate.h"
#include "runtime/common/error.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

class DemoCsvTest : public ::testing::Test {
 protected:
  std::filesystem::path Write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  // Expects ReadDemoCsv to fail with a message containing every fragment.
  void ExpectError(const std::string& text, const std::vector<std::string>& fragments) {
    const auto p = Write("bad.csv", text);
    try {
      ReadDemoCsv(p);
      ADD_FAILURE() << "accepted:\n" << text;
    } catch (const InputError& e) {
      for (const auto& f : fragments) {
        EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
            << "message '" << e.what() << "' lacks '" << f << "'";
      }
    }
  }
  std::filesystem::path dir_ = testing::FreshTempDir("demo_csv");
};

TEST_F(DemoCsvTest, ReadsColumnsByNameAndShiftsToTheLastSample) {
  const auto p = Write("ok.csv",
                       "t,demo,y,x,vy,vx\n"
                       "0,0,2,1,0,1\n0.1,0,2,1.1,0,1\n0.2,0,2,1.2,0,1\n"
                       "0,5,0,0,1,0\n0.5,5,0.5,0,1,0\n1.0,5,1.0,0,1,0\n1.5,5,1.5,0,1,0\n");
  const DemoSet set = ReadDemoCsv(p);
  ASSERT_EQ(set.dim(), 2);
  EXPECT_EQ(set.position_names, (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(set.velocities_from_file);
  ASSERT_EQ(set.demos.size(), 2u);
  EXPECT_EQ(set.demos[1].id, 5);
  EXPECT_EQ(set.demos[1].first_line, 5);
  EXPECT_NEAR(set.demos[0].x(0, 0), -0.2, 1e-12);  // x shifted by the last sample, 1.2
  EXPECT_NEAR(set.demos[0].x(1, 0), 0.0, 1e-12);
  EXPECT_NEAR(set.demos[1].x(1, 0), -1.5, 1e-12);
  EXPECT_EQ(set.demos[1].x.col(3).norm(), 0.0);
  EXPECT_EQ(set.demos[0].xdot(0, 1), 1.0);
}

TEST_F(DemoCsvTest, GivenTargetAndNoShift) {
  const auto p = Write("ok.csv", "demo,t,x\n0,0,3\n0,1,2\n0,2,1.5\n");
  DemoCsvOptions o;
  o.target_frame = TargetFrame::kGiven;
  o.target = Eigen::VectorXd::Constant(1, 1.0);
  EXPECT_NEAR(ReadDemoCsv(p, o).demos[0].x(0, 0), 2.0, 1e-12);
  o.target_frame = TargetFrame::kNone;
  EXPECT_NEAR(ReadDemoCsv(p, o).demos[0].x(0, 2), 1.5, 1e-12);
  o.target_frame = TargetFrame::kGiven;
  o.target = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(ReadDemoCsv(p, o), InputError);
}

TEST_F(DemoCsvTest, SixDimensionsWithNumberedColumns) {
  std::string text = "demo,t,x1,x2,x3,x4,x5,x6\n";
  for (int i = 0; i < 5; ++i) {
    text += "2," + std::to_string(0.1 * i);
    for (int d = 1; d <= 6; ++d) text += "," + std::to_string(d * i);
    text += "\n";
  }
  const DemoSet set = ReadDemoCsv(Write("six.csv", text));
  ASSERT_EQ(set.dim(), 6);
  EXPECT_FALSE(set.velocities_from_file);
  for (int d = 0; d < 6; ++d) EXPECT_NEAR(set.demos[0].xdot(d, 2), 10.0 * (d + 1), 1e-9);
}

TEST_F(DemoCsvTest, DifferentiatesWithoutVelocityColumns) {
  std::string text = "demo,t,x,y,z\n";
  for (int i = 0; i < 200; ++i) {
    const double t = 0.01 * i + 0.002 * std::sin(i);  // non-uniform steps
    text += "0," + std::to_string(t) + "," + std::to_string(std::sin(t)) + "," +
            std::to_string(t * t) + ",1\n";
  }
  const DemoSet set = ReadDemoCsv(Write("nov.csv", text));
  const Demo& d = set.demos[0];
  double worst = 0;
  for (int i = 0; i < d.t.size(); ++i) {
    worst = std::max(worst, std::abs(d.xdot(0, i) - std::cos(d.t(i))));
    worst = std::max(worst, std::abs(d.xdot(1, i) - 2 * d.t(i)));
    worst = std::max(worst, std::abs(d.xdot(2, i)));
  }
  EXPECT_LT(worst, 2e-3);
}

TEST_F(DemoCsvTest, SmoothDerivativeAveragesNoise) {
  const int N = 400;
  Eigen::VectorXd t(N);
  Eigen::MatrixXd x(1, N);
  for (int i = 0; i < N; ++i) {
    t(i) = 0.01 * i;
    x(0, i) = 2.0 * t(i) + 1e-3 * ((i * 7919) % 13 - 6) / 6.0;
  }
  const Eigen::MatrixXd narrow = SmoothDerivative(t, x, 1);
  const Eigen::MatrixXd wide = SmoothDerivative(t, x, 8);
  const double err_narrow = (narrow.array() - 2.0).abs().mean();
  const double err_wide = (wide.array() - 2.0).abs().mean();
  EXPECT_LT(err_wide, 0.3 * err_narrow);
}

TEST_F(DemoCsvTest, RejectsBadInputWithFileLineAndReason) {
  ExpectError("", {"bad.csv", "empty file"});
  ExpectError("demo,x,y\n0,1,2\n", {"bad.csv:1", "missing column 't'"});
  ExpectError("demo,t,y\n0,0,1\n", {"bad.csv:1", "missing position columns"});
  ExpectError("demo,t,x,y,vx\n0,0,1,1,1\n", {"bad.csv:1", "velocity columns"});
  ExpectError("demo,t,x,q\n0,0,1,1\n", {"bad.csv:1", "unknown column 'q'"});
  ExpectError("demo,t,x,x\n0,0,1,1\n", {"bad.csv:1", "appears twice"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,abc,1\n0,0.2,1,1\n",
              {"bad.csv:3", "'x'", "not a number"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,nan,1\n0,0.2,1,1\n", {"bad.csv:3", "'x'", "finite"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,1,inf\n0,0.2,1,1\n", {"bad.csv:3", "'y'", "finite"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,1,1\n0,0.1,1,1\n", {"bad.csv:4", "does not increase"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,1,1\n1,0,1,1\n1,1,1,1\n1,2,1,1\n",
              {"bad.csv:2", "demo 0", "2 samples", "at least 3"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,1\n0,0.2,1,1\n",
              {"bad.csv:3", "expected 4 fields", "got 3"});
  ExpectError("demo,t,x,y\n0,0,1,1\n0,0.1,1,1,7\n", {"bad.csv:3", "expected 4 fields"});
  ExpectError("demo,t,x\n0,0,1\n0,1,1\n0,2,1\n1,0,1\n1,1,1\n1,2,1\n0,3,1\n",
              {"bad.csv:8", "not contiguous"});
  ExpectError("demo,t,x\n0.5,0,1\n", {"bad.csv:2", "not an integer"});
  ExpectError("demo,t,x\n", {"bad.csv", "no samples"});
  EXPECT_THROW(ReadDemoCsv(dir_ / "missing.csv"), InputError);
}

TEST_F(DemoCsvTest, WriteThenReadRoundTrips) {
  DemoSet set;
  set.position_names = {"x", "y", "z"};
  for (int id : {0, 3}) {
    Demo d;
    d.id = id;
    d.t = Eigen::VectorXd::LinSpaced(5, 0.0, 0.4);
    d.x = Eigen::MatrixXd::Random(3, 5);
    d.x.col(4).setZero();
    d.xdot = Eigen::MatrixXd::Random(3, 5);
    set.demos.push_back(d);
  }
  const auto p = dir_ / "rt.csv";
  WriteDemoCsv(p, set);
  const DemoSet back = ReadDemoCsv(p);
  ASSERT_EQ(back.demos.size(), 2u);
  EXPECT_TRUE(back.velocities_from_file);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(back.demos[i].id, set.demos[i].id);
    EXPECT_TRUE(back.demos[i].x.isApprox(set.demos[i].x, 1e-9));
    EXPECT_TRUE(back.demos[i].xdot.isApprox(set.demos[i].xdot, 1e-9));
  }
  EXPECT_THROW(WriteDemoCsv(dir_ / "no_such_folder" / "x.csv", set), InputError);
}

}  // namespace
}  // namespace kg
