// CleanDemos on recordings with known defects: a lasting jump (lost samples)
// is refilled and the times shifted, a one-sample spike is replaced, both
// with and without velocity columns; a corrupt value fails with its line;
// resting samples are trimmed; resampling by arc length gives even steps;
// SubsampleDemos takes points from every demo.

#include "learn/demos_io/demo_clean.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learn/demos_io/demo_subsample.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// A 2-D demo along a quarter circle of radius 0.5 at 100 Hz, resting 0.2 s
// at both ends; velocities from the formula.
Demo Arc(int id) {
  std::vector<double> t;
  std::vector<Eigen::Vector2d> x, v;
  for (int i = 0; i < 240; ++i) {
    const double ti = 0.01 * i;
    const double s = std::clamp((ti - 0.2) / 2.0, 0.0, 1.0);
    const double a = 0.5 * M_PI * (3 * s * s - 2 * s * s * s);
    const double da = (ti > 0.2 && ti < 2.2) ? 0.5 * M_PI * (6 * s - 6 * s * s) / 2.0 : 0;
    t.push_back(ti);
    x.emplace_back(0.5 * std::cos(a), 0.5 * std::sin(a));
    v.emplace_back(-0.5 * std::sin(a) * da, 0.5 * std::cos(a) * da);
  }
  Demo d;
  d.id = id;
  d.first_line = 2 + 240 * id;
  const int N = static_cast<int>(t.size());
  d.t = Eigen::Map<Eigen::VectorXd>(t.data(), N);
  d.x.resize(2, N);
  d.xdot.resize(2, N);
  for (int i = 0; i < N; ++i) {
    d.x.col(i) = x[i];
    d.xdot.col(i) = v[i];
  }
  return d;
}

// Drops samples [from, from + n) while keeping the clock at 100 Hz.
Demo DropSamples(const Demo& d, int from, int n) {
  Demo r = d;
  const int N = static_cast<int>(d.t.size()) - n;
  r.t = Eigen::VectorXd::LinSpaced(N, 0.0, 0.01 * (N - 1));
  r.x.resize(2, N);
  r.xdot.resize(2, N);
  for (int i = 0, j = 0; i < d.t.size(); ++i) {
    if (i >= from && i < from + n) continue;
    r.x.col(j) = d.x.col(i);
    r.xdot.col(j) = d.xdot.col(i);
    ++j;
  }
  return r;
}

DemoSet Set(std::vector<Demo> demos, bool velocities) {
  DemoSet s;
  s.source = "rec.csv";
  s.position_names = {"x", "y"};
  s.velocities_from_file = velocities;
  s.demos = std::move(demos);
  return s;
}

TEST(DemoCleanTest, RefillsLostSamplesWithAndWithoutVelocities) {
  for (bool velocities : {true, false}) {
    const Demo full = Arc(0);
    DemoSet set = Set({DropSamples(full, 110, 15)}, velocities);
    DemoCleanOptions o;
    o.trim_rest = false;
    o.smooth_half_window = 0;
    DemoCleanReport report;
    const DemoSet clean = CleanDemos(set, o, &report);
    ASSERT_EQ(report.demos.size(), 1u);
    ASSERT_EQ(report.demos[0].glitches.size(), 1u) << report.Text();
    const DemoGlitch& g = report.demos[0].glitches[0];
    EXPECT_FALSE(g.spike);
    EXPECT_EQ(g.line, 2 + 110);
    EXPECT_NEAR(g.samples_inserted, 15, 4) << report.Text();
    EXPECT_NEAR(g.gap_seconds, 0.16, 0.05);
    // The refilled demo is close to the recording before the loss.
    const Demo& d = clean.demos[0];
    EXPECT_NEAR(d.t(d.t.size() - 1), full.t(full.t.size() - 1), 0.05);
    double worst = 0;
    for (int i = 0; i + 1 < d.x.cols(); ++i) {
      worst = std::max(worst, (d.x.col(i + 1) - d.x.col(i)).norm());
    }
    EXPECT_LT(worst, 0.02) << "velocities " << velocities;
  }
}

TEST(DemoCleanTest, ReplacesASpikeAndRefusesACorruptValue) {
  Demo d = Arc(0);
  const Eigen::Vector2d truth = d.x.col(100);
  d.x(0, 100) += 0.08;
  DemoCleanOptions o;
  o.trim_rest = false;
  o.smooth_half_window = 0;
  DemoCleanReport report;
  const DemoSet clean = CleanDemos(Set({d}, true), o, &report);
  ASSERT_EQ(report.num_glitches(), 1) << report.Text();
  EXPECT_TRUE(report.demos[0].glitches[0].spike);
  EXPECT_EQ(clean.demos[0].x.cols(), d.x.cols());
  EXPECT_LT((clean.demos[0].x.col(100) - truth).norm(), 1e-3);
  d.x(0, 100) = 1e308;
  try {
    CleanDemos(Set({d}, true), o, &report);
    FAIL() << "a corrupt value was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rec.csv:102"), std::string::npos) << e.what();
  }
}

TEST(DemoCleanTest, TrimsRestAndResamplesByArcLength) {
  DemoCleanOptions o;
  o.resample = ResampleMode::kArcLength;
  o.resample_step = 0.01;
  DemoCleanReport report;
  const DemoSet clean = CleanDemos(Set({Arc(0), Arc(1)}, true), o, &report);
  EXPECT_EQ(report.num_glitches(), 0) << report.Text();
  for (const auto& e : report.demos) {
    EXPECT_GT(e.trimmed_start, 10);
    EXPECT_GT(e.trimmed_end, 10);
  }
  const Demo& d = clean.demos[0];
  for (int i = 0; i + 2 < d.x.cols(); ++i) {
    EXPECT_NEAR((d.x.col(i + 1) - d.x.col(i)).norm(), 0.01, 1e-3);
  }
  EXPECT_NE(report.Text().find("demo 1:"), std::string::npos);
}

TEST(DemoCleanTest, SubsamplesEveryDemoWhateverItsLength) {
  std::vector<Demo> demos = {Arc(0), DropSamples(Arc(1), 0, 150)};
  SubsampleOptions o;
  o.points_per_demo = 30;
  const std::vector<Demo> s = SubsampleDemos(demos, o);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].x.cols(), 30);
  EXPECT_EQ(s[1].x.cols(), 30);
  EXPECT_EQ(s[0].x.col(0), demos[0].x.col(0));
  EXPECT_EQ(s[0].x.col(29), demos[0].x.col(demos[0].x.cols() - 1));
  o.points_per_demo = 1;
  EXPECT_THROW(SubsampleDemos(demos, o), ArgumentError);
}

}  // namespace
}  // namespace kg
