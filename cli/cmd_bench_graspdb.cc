// kgrasp bench graspdb --json FILE: the grasp database of every shipped
// object, timed (median of --repeats runs): build seconds (goal < 1 s with
// FCL's hierarchy), hypotheses checked per second (goal >= 1e4), kept grasps
// and the fraction passing force closure. Writes JSON and a PNG.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "grasp_db/database/grasp_database.h"
#include "models/kitchenware.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "viz/figure.h"

namespace kg::cli {
namespace {

constexpr double kBuildGoalS = 1.0;
constexpr double kChecksGoal = 1e4;

struct Options {
  std::string json;
  std::string png;
  std::vector<std::string> objects;
  int repeats = 3;
};

struct Entry {
  std::string object;
  GraspDatabaseSummary summary;  // of the run with the median build time
  int top_down_fc = 0;           // force-closure grasps approaching along -z_O (from above)
  double best_score = 0.0;
};


void DrawBench(const std::vector<Entry>& entries, const std::string& png) {
  viz::Figure fig(1500, 480, 1, 3);
  fig.SetTitle("kgrasp bench graspdb: BADGr + WSG 50 + FCL per shipped object");
  const double n = static_cast<double>(entries.size());
  std::vector<double> x, build, checks, kept, fc;
  for (size_t i = 0; i < entries.size(); ++i) {
    x.push_back(static_cast<double>(i));
    build.push_back(entries[i].summary.total_s);
    checks.push_back(entries[i].summary.hypotheses_per_s());
    kept.push_back(entries[i].summary.kept);
    fc.push_back(entries[i].summary.force_closure);
  }
  auto label = [&](viz::Panel& p, const std::vector<double>& y) {
    for (size_t i = 0; i < entries.size(); ++i)
      p.Text(x[i] - 0.35, y[i], entries[i].object, viz::kBlack, 10);
  };
  viz::Panel& a = fig.panel(0, 0);
  a.SetTitle("build seconds (incl. FCL hierarchy)");
  a.SetLabels("object", "s");
  a.Bars(x, build, 0.7, viz::Palette(0), "build");
  a.Line({-0.5, n - 0.5}, {kBuildGoalS, kBuildGoalS}, viz::Palette(3), 1.5, "goal 1 s");
  label(a, build);
  viz::Panel& b = fig.panel(0, 1);
  b.SetTitle("hypotheses checked per second");
  b.SetLabels("object", "1/s");
  b.Bars(x, checks, 0.7, viz::Palette(1), "checks/s");
  b.Line({-0.5, n - 0.5}, {kChecksGoal, kChecksGoal}, viz::Palette(3), 1.5, "goal 1e4");
  label(b, checks);
  viz::Panel& c = fig.panel(0, 2);
  c.SetTitle("kept grasps and force closure");
  c.SetLabels("object", "grasps");
  std::vector<double> xl, xr;
  for (double v : x) {
    xl.push_back(v - 0.18);
    xr.push_back(v + 0.18);
  }
  c.Bars(xl, kept, 0.36, viz::Palette(2), "kept");
  c.Bars(xr, fc, 0.36, viz::Palette(4), "force closure");
  label(c, kept);
  WriteFileAtomically(png, fig.EncodePng());
}

int Run(const Options& opt) {
  if (opt.repeats < 1) throw ArgumentError("--repeats must be >= 1");
  const std::vector<std::string> names = opt.objects.empty() ? KitchenwareNames() : opt.objects;
  std::vector<Entry> entries;
  ProgressLine progress;
  for (const std::string& name : names) {
    const KitchenObject obj = MakeKitchenObject(name);
    std::vector<GraspDatabase> runs;
    for (int r = 0; r < opt.repeats; ++r) {
      progress.Update("[bench graspdb] " + name + " run " + std::to_string(r + 1) + "/" + std::to_string(opt.repeats));
      runs.push_back(BuildGraspDatabase(obj.mesh, name, GraspDatabaseOptions{}));
    }
    std::sort(runs.begin(), runs.end(),
              [](const auto& a, const auto& b) { return a.summary.total_s < b.summary.total_s; });
    const GraspDatabase& median = runs[runs.size() / 2];
    Entry e{name, median.summary};
    for (const Grasp& g : median.grasps.grasps())
      e.top_down_fc += g.force_closure && g.approach_O().z() < -0.95;
    e.best_score = median.grasps.empty() ? 0.0 : median.grasps[0].score;
    entries.push_back(e);
  }
  progress.Finish();

  std::printf("%-12s %6s %8s %8s %8s %6s %6s %6s %6s %9s %10s %8s\n", "object", "tris", "build_s",
              "bvh_s", "check_s", "boxes", "hyps", "kept", "fc", "fc_frac", "checks/s", "topdown");
  nlohmann::json list = nlohmann::json::array();
  bool all_build = true, all_checks = true;
  for (const Entry& e : entries) {
    const GraspDatabaseSummary& s = e.summary;
    std::printf("%-12s %6d %8.3f %8.3f %8.4f %6d %6d %6d %6d %9.2f %10.0f %8d\n", e.object.c_str(),
                s.triangles, s.total_s, s.bvh_s, s.check_s, s.boxes, s.hypotheses, s.kept,
                s.force_closure, s.force_closure_fraction(), s.hypotheses_per_s(), e.top_down_fc);
    all_build = all_build && s.total_s < kBuildGoalS;
    all_checks = all_checks && s.hypotheses_per_s() >= kChecksGoal;
    list.push_back({{"object", e.object},
                    {"triangles", s.triangles},
                    {"build_s", s.total_s},
                    {"decompose_s", s.decompose_s},
                    {"bvh_s", s.bvh_s},
                    {"check_s", s.check_s},
                    {"quality_s", s.quality_s},
                    {"boxes", s.boxes},
                    {"hypotheses", s.hypotheses},
                    {"too_wide", s.too_wide},
                    {"palm_collides", s.palm_collides},
                    {"both_fingers", s.both_fingers},
                    {"one_finger", s.one_finger},
                    {"no_contact", s.no_contact},
                    {"shifted", s.shifted},
                    {"kept", s.kept},
                    {"force_closure", s.force_closure},
                    {"force_closure_fraction", s.force_closure_fraction()},
                    {"checks_per_s", s.hypotheses_per_s()},
                    {"placements", s.placements},
                    {"top_down_force_closure", e.top_down_fc},
                    {"best_score", e.best_score}});
  }
  std::printf(
      "goals: build < %.0f s for every object: %s; >= %.0e hypotheses/s for every object: %s\n",
      kBuildGoalS, all_build ? "met" : "NOT met", kChecksGoal, all_checks ? "met" : "NOT met");
  const nlohmann::json out = {
      {"benchmark", "graspdb"},
      {"repeats", opt.repeats},
      {"statistic", "median build time over repeats"},
      {"options", nlohmann::json::parse(GraspDatabaseOptions{}.ToJson())},
      {"goals", {{"build_s_below", kBuildGoalS}, {"checks_per_s_at_least", kChecksGoal}}},
      {"build_goal_met", all_build},
      {"checks_goal_met", all_checks},
      {"objects", list}};
  if (!opt.json.empty()) WriteFileAtomically(opt.json, out.dump(2) + "\n");
  const std::string png =
      !opt.png.empty()
          ? opt.png
          : (opt.json.empty() ? ""
                              : std::filesystem::path(opt.json).replace_extension(".png").string());
  if (!png.empty()) DrawBench(entries, png);
  if (!opt.json.empty())
    std::printf("wrote %s%s%s\n", opt.json.c_str(), png.empty() ? "" : " and ", png.c_str());
  return 0;
}

const Registrar kReg(
    "bench graspdb",
    "Grasp database of every shipped object: build time, checks/s, kept grasps, force closure",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--json", opt->json, "write the figures as JSON here");
      app.add_option("--png", opt->png, "write the bar charts here (default: JSON path .png)");
      app.add_option("--objects", opt->objects, "comma-separated subset (default: all)")
          ->delimiter(',');
      app.add_option("--repeats", opt->repeats, "runs per object; the median build is reported")
          ->capture_default_str();
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
