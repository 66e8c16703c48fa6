#pragma once
// `kgrasp bench graspdb`: the grasp database of each shipped kitchenware
// object built `repeats` times; the run with the median build time is
// reported: build seconds (goal < 1 s with FCL's hierarchy), hypotheses
// checked per second (goal >= 1e4), kept grasps, the fraction passing force
// closure and the force-closure grasps from above.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grasp_db/database/grasp_database.h"
#include "viz/figure.h"

namespace kg {

inline constexpr double kGraspDbBuildGoalS = 1.0;  // s per object, hierarchies included
inline constexpr double kGraspDbChecksGoal = 1e4;  // hypotheses checked per second

struct GraspDbBenchOptions {
  std::vector<std::string> objects;  // shipped kitchenware names; empty: all (KitchenwareNames())
  int repeats = 3;                   // builds per object (>= 1); the median build is reported
  GraspDatabaseOptions database;     // the builder's settings (defaults: those of the bundles)

  bool IsValid(std::string* error) const;
};

struct GraspDbBenchEntry {
  std::string object;
  GraspDatabaseSummary summary;    // of the build with the median total time
  int top_down_force_closure = 0;  // its force-closure grasps approaching along -z_O (from above)
  double best_score = 0.0;         // its best grasp's score (0 for an empty set)
};

struct GraspDbBenchResult {
  GraspDbBenchOptions options;
  std::vector<GraspDbBenchEntry> objects;  // in the order of the names

  bool build_goal_met() const;   // every object built in under kGraspDbBuildGoalS
  bool checks_goal_met() const;  // every object checked at least kGraspDbChecksGoal hypotheses/s
};

// Called before each build with the object, the build's number (1-based)
// and the repeats.
using GraspDbBenchProgress = std::function<void(const std::string& object, int run, int repeats)>;

// Runs the benchmark. Throws kg::ArgumentError for invalid options or an
// unknown object name (before building anything).
GraspDbBenchResult RunGraspDbBenchmark(const GraspDbBenchOptions& options,
                                       const GraspDbBenchProgress& progress = nullptr);

// {"benchmark": "graspdb", repeats, statistic, options, goals, build_goal_met,
// checks_goal_met, "objects": [{object, triangles, build_s, ..., checks_per_s,
// top_down_force_closure, best_score}]}.
nlohmann::json GraspDbBenchJson(const GraspDbBenchResult& result);

// The table and the goals line the CLI prints.
std::vector<std::string> GraspDbBenchReport(const GraspDbBenchResult& result);

// Bar charts per object: build seconds, checks per second (each against its
// goal), kept and force-closure grasps (1500 x 480 pixels).
viz::Figure GraspDbBenchFigure(const GraspDbBenchResult& result);

}  // namespace kg
