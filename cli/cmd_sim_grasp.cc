// kgrasp sim grasp [--scene FILE] --object NAME --grasp K: executes grasp K of
// the object's grasp set kinematically in the MuJoCo world of the scene (IK
// to the pre-grasp, approach, close, lift by the LiftRule: 10 cm, more when
// the object could swing down about the fingers) and reports whether the
// object came up with the gripper. --all runs every grasp of the set (each
// in a fresh world, sim/physics/grasp_trial.h) and counts the successes.
// Without --scene the object stands alone on the table, --ahead metres
// (0.65) in front of the arm (sim/scene/object_ahead_scene.h).

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "cli/command_registry.h"
#include "cli/progress_line.h"
#include "runtime/bundle/bundle_reader.h"
#include "runtime/bundle/bundle_sections.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "runtime/grasp/grasp_set_io.h"
#include "sim/physics/grasp_trial.h"
#include "sim/scene/object_ahead_scene.h"
#include "sim/scene/scene_geometry.h"
#include "sim/scene/scene_io.h"

namespace kg::cli {
namespace {

struct Options {
  std::string scene;
  double ahead = 0.65;
  std::string object;
  std::string bundles = "out/bundles";
  std::string grasps;  // bundle holding /grasps; default <bundles>/<object>.h5
  int grasp = -1;
  bool all = false;
  int limit = 0;
  double lift = 0.10;
  double force = 40.0;
  unsigned seed = 1;
  std::string json;
};

nlohmann::json ResultJson(int k, const Grasp& g, const GraspTrialResult& r) {
  const Eigen::Vector3d p = g.X_OG.translation(), a = g.X_OG.linear().col(2),
                        x = g.X_OG.linear().col(0);
  return {{"grasp", k},
          {"score", g.score},
          {"p_OG_m", {p.x(), p.y(), p.z()}},
          {"approach_O", {a.x(), a.y(), a.z()}},
          {"closing_O", {x.x(), x.y(), x.z()}},
          {"opening_m", g.opening},
          {"contact_width_m", g.width},
          {"force_closure", g.force_closure},
          {"outcome", ToString(r.outcome)},
          {"lifted", r.lifted()},
          {"reason", r.reason},
          {"yaw_deg", r.yaw * 180.0 / M_PI},
          {"lift_height_m", r.lift_height},
          {"object_rise_m", r.object_rise},
          {"pinch_slip_m", r.pinch_slip},
          {"origin_rise_m", r.origin_rise},
          {"tilt_deg", r.tilt * 180.0 / M_PI},
          {"gripper_rise_m", r.gripper_rise},
          {"object_shift_m", r.object_shift},
          {"width_closed_m", r.width_closed},
          {"width_final_m", r.width_final},
          {"holding", r.holding},
          {"finger_contacts", r.finger_contacts},
          {"table_contact", r.table_contact},
          {"object_on_table", r.object_on_table},
          {"sim_time_s", r.sim_time},
          {"wall_time_s", r.wall_time}};
}

int Run(const Options& opt) {
  if (opt.all == (opt.grasp >= 0)) throw ArgumentError("give exactly one of --grasp K and --all");
  Scene scene =
      opt.scene.empty() ? ObjectAheadScene(opt.object, opt.ahead) : ReadSceneFile(opt.scene);
  LoadSceneGeometry(scene, opt.bundles);
  int object = -1;
  for (int i = 0; i < static_cast<int>(scene.objects.size()) && object < 0; ++i) {
    if (scene.objects[i].name == opt.object) object = i;
  }
  if (object < 0) {
    std::string names;
    for (const SceneObject& o : scene.objects) names += (names.empty() ? "" : ", ") + o.name;
    throw InputError(opt.scene + ": no object '" + opt.object + "' in the scene (it has: " + names +
                     ")");
  }
  const std::filesystem::path grasp_file =
      opt.grasps.empty() ? std::filesystem::path(opt.bundles) / (opt.object + ".h5")
                         : std::filesystem::path(opt.grasps);
  const BundleReader reader(grasp_file);
  const GraspSet set = ReadGraspSet(reader.Section(kGraspSection));
  if (set.empty()) throw InputError(grasp_file.string() + ":/grasps: the grasp set is empty");
  if (opt.grasp >= static_cast<int>(set.size())) {
    throw InputError("--grasp " + std::to_string(opt.grasp) + ": the set has " +
                     std::to_string(set.size()) + " grasps (0.." + std::to_string(set.size() - 1) +
                     ")");
  }

  GraspTrialOptions trial;
  trial.lift.min_height = opt.lift;
  trial.grip_force = opt.force;
  std::mt19937 rng(opt.seed);
  int first = opt.grasp, last = opt.grasp;
  if (opt.all) {
    first = 0;
    last = static_cast<int>(set.size()) - 1;
    if (opt.limit > 0) last = std::min(last, opt.limit - 1);
  }
  ProgressLine progress;
  const GraspTrials trials = RunGraspTrials(
      scene, object, set, first, last, SimWorldOptions(), trial, rng,
      [&](const GraspTrials& so_far) {
        const int k = so_far.first + static_cast<int>(so_far.results.size()) - 1;
        const GraspTrialResult& r = so_far.results.back();
        if (opt.all) {
          progress.Update("grasp " + std::to_string(k + 1 - first) + "/" +
                          std::to_string(last + 1 - first) + ": " +
                          std::to_string(so_far.count(GraspOutcome::kLifted)) + " lifted");
        }
        std::cout << opt.object << " grasp " << k << " (score " << std::setprecision(3)
                  << set[k].score << "): " << ToString(r.outcome) << " -- " << r.reason << "\n";
      });
  progress.Finish();
  const int tried = last - first + 1;
  const int lifted = trials.count(GraspOutcome::kLifted),
            tilted = trials.count(GraspOutcome::kTilted),
            not_lifted = trials.count(GraspOutcome::kNotLifted),
            unreachable = trials.count(GraspOutcome::kUnreachable);
  if (opt.all) {
    std::cout << opt.object << ": " << lifted << " of " << tried << " grasps lifted, " << tilted
              << " tilted (still on the table), " << not_lifted << " not lifted, " << unreachable
              << " unreachable\n";
  }
  if (!opt.json.empty()) {
    nlohmann::json results = nlohmann::json::array();
    for (int i = 0; i < tried; ++i)
      results.push_back(ResultJson(first + i, set[first + i], trials.results[i]));
    nlohmann::json j = {
        {"scene", opt.scene.empty() ? nlohmann::json(nullptr) : nlohmann::json(opt.scene)},
        {"ahead_m", opt.scene.empty() ? nlohmann::json(opt.ahead) : nlohmann::json(nullptr)},
        {"object", opt.object},
        {"grasp_file", grasp_file.string()},
        {"grasps_in_set", set.size()},
        {"tried", tried},
        {"lifted", lifted},
        {"tilted", tilted},
        {"not_lifted", not_lifted},
        {"unreachable", unreachable},
        {"min_lift_m", opt.lift},
        {"grip_force_n", opt.force},
        {"seed", opt.seed},
        {"results", results}};
    WriteFileAtomically(opt.json, j.dump(2) + "\n");
  }
  return 0;
}

const Registrar kReg(
    "sim grasp",
    "Execute a grasp of an object's grasp set in the MuJoCo world (IK, approach, close, lift) and "
    "report "
    "whether the object came up",
    [](CLI::App& app) -> RunFn {
      auto opt = std::make_shared<Options>();
      app.add_option("--scene", opt->scene,
                     "scene file (JSON); default: the object alone on the table, --ahead metres "
                     "in front of the arm");
      app.add_option("--ahead", opt->ahead,
                     "without --scene: metres from the arm base to the object, towards the "
                     "table's centre")
          ->capture_default_str()
          ->check(CLI::Range(0.2, 1.0));
      app.add_option("--object", opt->object,
                     "name of the scene object to grasp (the first of that name)")
          ->required();
      app.add_option("--grasp", opt->grasp, "index K into the object's grasp set (best first)")
          ->check(CLI::NonNegativeNumber);
      app.add_flag("--all", opt->all,
                   "try every grasp of the set, each in a fresh world, and count successes");
      app.add_option("--limit", opt->limit, "with --all: only the first N grasps")
          ->check(CLI::PositiveNumber);
      app.add_option("--bundles", opt->bundles,
                     "folder of <name>.h5 bundles (collision geometry, grasps)")
          ->capture_default_str();
      app.add_option("--grasps", opt->grasps,
                     "bundle holding the /grasps section (default <bundles>/<object>.h5)");
      app.add_option(
             "--lift", opt->lift,
             "least lift height, metres (more when the object could swing down to the table)")
          ->capture_default_str()
          ->check(CLI::PositiveNumber);
      app.add_option("--force", opt->force, "grip force per finger, newtons (WSG 50: up to 80)")
          ->capture_default_str()
          ->check(CLI::Range(0.1, 80.0));
      app.add_option("--seed", opt->seed, "seed of the IK restarts")->capture_default_str();
      app.add_option("--json", opt->json, "also write the results as JSON");
      return [opt] { return Run(*opt); };
    });

}  // namespace
}  // namespace kg::cli
