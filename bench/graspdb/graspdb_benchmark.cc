#include "bench/graspdb/graspdb_benchmark.h"

#include <algorithm>
#include <cstdio>

#include "models/kitchenware.h"
#include "runtime/common/error.h"

namespace kg {

bool GraspDbBenchOptions::IsValid(std::string* error) const {
  std::string why;
  if (repeats < 1)
    why = "repeats must be >= 1, got " + std::to_string(repeats);
  else if (!database.IsValid(&why))
    why = "database: " + why;
  if (error) *error = why;
  return why.empty();
}

bool GraspDbBenchResult::build_goal_met() const {
  return std::all_of(objects.begin(), objects.end(), [](const GraspDbBenchEntry& e) {
    return e.summary.total_s < kGraspDbBuildGoalS;
  });
}

bool GraspDbBenchResult::checks_goal_met() const {
  return std::all_of(objects.begin(), objects.end(), [](const GraspDbBenchEntry& e) {
    return e.summary.hypotheses_per_s() >= kGraspDbChecksGoal;
  });
}

GraspDbBenchResult RunGraspDbBenchmark(const GraspDbBenchOptions& options,
                                       const GraspDbBenchProgress& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  GraspDbBenchResult result;
  result.options = options;
  const std::vector<std::string> known = KitchenwareNames();
  const std::vector<std::string> names = options.objects.empty() ? known : options.objects;
  for (const std::string& name : names) {
    if (std::find(known.begin(), known.end(), name) == known.end())
      MakeKitchenObject(name);  // throws
  }
  for (const std::string& name : names) {
    const KitchenObject obj = MakeKitchenObject(name);
    std::vector<GraspDatabase> runs;
    for (int r = 0; r < options.repeats; ++r) {
      if (progress) progress(name, r + 1, options.repeats);
      runs.push_back(BuildGraspDatabase(obj.mesh, name, options.database));
    }
    std::sort(runs.begin(), runs.end(),
              [](const auto& a, const auto& b) { return a.summary.total_s < b.summary.total_s; });
    const GraspDatabase& median = runs[runs.size() / 2];
    GraspDbBenchEntry e{name, median.summary};
    for (const Grasp& g : median.grasps.grasps())
      e.top_down_force_closure += g.force_closure && g.approach_O().z() < -0.95;
    e.best_score = median.grasps.empty() ? 0.0 : median.grasps[0].score;
    result.objects.push_back(e);
  }
  return result;
}

nlohmann::json GraspDbBenchJson(const GraspDbBenchResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const GraspDbBenchEntry& e : r.objects) {
    const GraspDatabaseSummary& s = e.summary;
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
                    {"top_down_force_closure", e.top_down_force_closure},
                    {"best_score", e.best_score}});
  }
  return {{"benchmark", "graspdb"},
          {"repeats", r.options.repeats},
          {"statistic", "median build time over repeats"},
          {"options", nlohmann::json::parse(r.options.database.ToJson())},
          {"goals",
           {{"build_s_below", kGraspDbBuildGoalS}, {"checks_per_s_at_least", kGraspDbChecksGoal}}},
          {"build_goal_met", r.build_goal_met()},
          {"checks_goal_met", r.checks_goal_met()},
          {"objects", list}};
}

std::vector<std::string> GraspDbBenchReport(const GraspDbBenchResult& r) {
  std::vector<std::string> out;
  char line[400];
  std::snprintf(line, sizeof(line), "%-12s %6s %8s %8s %8s %6s %6s %6s %6s %9s %10s %8s", "object",
                "tris", "build_s", "bvh_s", "check_s", "boxes", "hyps", "kept", "fc", "fc_frac",
                "checks/s", "topdown");
  out.push_back(line);
  for (const GraspDbBenchEntry& e : r.objects) {
    const GraspDatabaseSummary& s = e.summary;
    std::snprintf(line, sizeof(line),
                  "%-12s %6d %8.3f %8.3f %8.4f %6d %6d %6d %6d %9.2f %10.0f %8d", e.object.c_str(),
                  s.triangles, s.total_s, s.bvh_s, s.check_s, s.boxes, s.hypotheses, s.kept,
                  s.force_closure, s.force_closure_fraction(), s.hypotheses_per_s(),
                  e.top_down_force_closure);
    out.push_back(line);
  }
  std::snprintf(
      line, sizeof(line),
      "goals: build < %.0f s for every object: %s; >= %.0e hypotheses/s for every object: %s",
      kGraspDbBuildGoalS, r.build_goal_met() ? "met" : "NOT met", kGraspDbChecksGoal,
      r.checks_goal_met() ? "met" : "NOT met");
  out.push_back(line);
  return out;
}

viz::Figure GraspDbBenchFigure(const GraspDbBenchResult& r) {
  viz::Figure fig(1500, 480, 1, 3);
  fig.SetTitle("kgrasp bench graspdb: BADGr + WSG 50 + FCL per shipped object");
  const std::vector<GraspDbBenchEntry>& entries = r.objects;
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
  a.Line({-0.5, n - 0.5}, {kGraspDbBuildGoalS, kGraspDbBuildGoalS}, viz::Palette(3), 1.5,
         "goal 1 s");
  label(a, build);
  viz::Panel& b = fig.panel(0, 1);
  b.SetTitle("hypotheses checked per second");
  b.SetLabels("object", "1/s");
  b.Bars(x, checks, 0.7, viz::Palette(1), "checks/s");
  b.Line({-0.5, n - 0.5}, {kGraspDbChecksGoal, kGraspDbChecksGoal}, viz::Palette(3), 1.5,
         "goal 1e4");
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
  return fig;
}

}  // namespace kg
