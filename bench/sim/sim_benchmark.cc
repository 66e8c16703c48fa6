#include "bench/sim/sim_benchmark.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "bench/stats/sample_stats.h"
#include "models/kitchenware.h"
#include "runtime/arm/ik_solver.h"
#include "runtime/arm/kdl_lma_ik.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"
#include "sim/camera/sim_camera.h"
#include "sim/physics/grasp_trial.h"
#include "sim/scene/camera_placement.h"

namespace kg {

bool SimBenchOptions::IsValid(std::string* error) const {
  std::string why;
  if (ik_poses < 1)
    why = "ik_poses must be >= 1, got " + std::to_string(ik_poses);
  else if (camera_frames < 1)
    why = "camera_frames must be >= 1, got " + std::to_string(camera_frames);
  else if (!(physics_seconds > 0))
    why = "physics_seconds must be > 0, got " + std::to_string(physics_seconds);
  else if (kinematics_repetitions < 1)
    why = "kinematics_repetitions must be >= 1, got " + std::to_string(kinematics_repetitions);
  if (error) *error = why;
  return why.empty();
}

double SimBenchResult::realtime_factor() const {
  return std::min({realtime_factor_idle, realtime_factor_motion, realtime_factor_trial});
}

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// The bench scene: three shipped objects on the table in front of the arm.
Scene BenchScene() {
  Scene scene;
  scene.X_WB = DefaultArmBase(scene.table);
  const std::vector<std::pair<std::string, Eigen::Vector2d>> placed = {
      {"tapered_cup", {0.7, 0.0}}, {"mug", {0.55, 0.25}}, {"soda_can", {0.55, -0.25}}};
  for (const auto& [name, xy] : placed) {
    SceneObject o;
    o.name = name;
    const KitchenObject k = MakeKitchenObject(name);
    o.geometry = k.collision();
    o.symmetry = k.symmetry;
    o.X_WO = Translation(Eigen::Vector3d(xy.x(), xy.y(), scene.table.height));
    scene.objects.push_back(std::move(o));
  }
  scene.X_WC = DefaultCameraPose(scene.table, scene.X_WB);
  return scene;
}

// Side grasp of the tapered cup at 70 mm up, approaching along +x_O.
Grasp CupSideGrasp() {
  Grasp g;
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitY();
  R.col(1) = Eigen::Vector3d::UnitZ();
  R.col(2) = Eigen::Vector3d::UnitX();
  g.X_OG = MakePose(R, Eigen::Vector3d(0.0, 0.0, 0.07));
  g.standoff = 0.1;
  g.opening = 0.1;
  g.width = 0.072;
  return g;
}

// The arm holding still among resting objects, the arm moving (joint
// sinusoids), and a full grasp-and-lift trial of the cup.
void MeasurePhysics(const Scene& scene, const SimBenchOptions& options, SimBenchResult& r) {
  const SimWorldOptions world_options;
  const ArmModel arm = KukaLwr4(world_options.gripper.X_GF().inverse());
  r.physics_timestep_s = world_options.timestep;
  {
    SimWorld world(scene, arm, world_options);
    const auto t0 = Clock::now();
    world.StepFor(options.physics_seconds);
    const double wall = Seconds(t0, Clock::now());
    r.realtime_factor_idle = options.physics_seconds / wall;
    r.steps_per_second_idle = world.steps() / wall;
  }
  {
    SimWorld world(scene, arm, world_options);
    const JointVector home = arm.home;
    const auto t0 = Clock::now();
    const int n = static_cast<int>(options.physics_seconds / world_options.timestep);
    for (int s = 0; s < n; ++s) {
      JointVector q = home;
      const double t = world.time();
      q[0] += 0.5 * std::sin(0.8 * t);
      q[1] += 0.2 * std::sin(1.1 * t);
      q[3] += 0.3 * std::sin(0.9 * t);
      q[5] += 0.3 * std::sin(1.3 * t);
      world.arm().CommandPositions(q);
      world.Step();
    }
    r.realtime_factor_motion = world.time() / Seconds(t0, Clock::now());
  }
  SimWorld world(scene, arm, world_options);
  std::mt19937 rng(options.seed);
  const GraspTrialResult trial = RunGraspTrial(world, 0, CupSideGrasp(), GraspTrialOptions(), rng);
  r.grasp_trial_warnings = world.warnings().total();
  r.realtime_factor_trial = trial.sim_time / trial.wall_time;
  r.grasp_trial_outcome = ToString(trial.outcome);
  r.grasp_trial_object_rise_m = trial.object_rise;
}

// Frames of the scene, one thread, noise on, after one warm-up frame.
void MeasureCamera(const Scene& scene, const SimBenchOptions& options, SimBenchResult& r) {
  SimCamera camera(scene);
  PointCloud cloud;
  camera.Capture(cloud);
  for (int f = 0; f < options.camera_frames; ++f) {
    const auto t0 = Clock::now();
    camera.Capture(cloud);
    r.camera_frame_ms.push_back(1e3 * Seconds(t0, Clock::now()));
  }
  r.camera_width = camera.intrinsics().width;
  r.camera_height = camera.intrinsics().height;
  r.camera_valid_points = CountValid(cloud);
}

void MeasureKinematics(const SimBenchOptions& options, SimBenchResult& r) {
  const SimWorldOptions world_options;
  const ArmModel arm = KukaLwr4(world_options.gripper.X_GF().inverse());
  const IkSolver ik{ArmKinematics(arm)};
  const ArmKinematics& kin = ik.kinematics();
  KdlLmaIk lma(arm);
  std::mt19937 rng(options.seed);
  std::vector<Pose> targets;
  std::vector<JointVector> sample_q;
  for (int t = 0; t < options.ik_poses; ++t) {
    JointVector q;
    for (int i = 0; i < kArmDof; ++i) {
      q[i] = std::uniform_real_distribution<double>(arm.limits.lower[i], arm.limits.upper[i])(rng);
    }
    sample_q.push_back(q);
    targets.push_back(kin.ToolPose(q));
  }
  for (const Pose& X : targets) {
    auto t0 = Clock::now();
    const IkResult s = ik.Solve(X, arm.home, rng);
    r.ik_ms.push_back(1e3 * Seconds(t0, Clock::now()));
    if (s.success()) {
      ++r.ik_successes;
      const Pose Xr = kin.ToolPose(s.q);
      r.ik_max_position_error_m =
          std::max(r.ik_max_position_error_m, (Xr.translation() - X.translation()).norm());
      r.ik_max_orientation_error_rad =
          std::max(r.ik_max_orientation_error_rad, RotationAngle(Xr.linear(), X.linear()));
      r.ik_limit_violations += kin.WithinLimits(s.q) ? 0 : 1;
    }
    JointVector q_lma;
    t0 = Clock::now();
    const bool ok = lma.Solve(X, arm.home, q_lma);
    r.kdl_lma_ms.push_back(1e3 * Seconds(t0, Clock::now()));
    if (ok) {
      ++r.kdl_lma_successes;
      r.kdl_lma_limit_violations += kin.WithinLimits(q_lma) ? 0 : 1;
    }
  }
  const int reps = options.kinematics_repetitions;
  volatile double sink = 0.0;  // keeps the timed calls from being optimised away
  auto t0 = Clock::now();
  for (int k = 0; k < reps; ++k)
    sink = sink + kin.ToolPose(sample_q[k % sample_q.size()]).translation().x();
  r.fk_us = 1e6 * Seconds(t0, Clock::now()) / reps;
  t0 = Clock::now();
  for (int k = 0; k < reps; ++k)
    sink = sink + kin.ToolJacobian(sample_q[k % sample_q.size()])(0, 0);
  r.jacobian_us = 1e6 * Seconds(t0, Clock::now()) / reps;
}

double Degrees(double rad) { return rad * 180.0 / M_PI; }

}  // namespace

SimBenchResult RunSimBenchmark(const SimBenchOptions& options, const SimBenchProgress& progress) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "options: ", why);
  SimBenchResult r;
  r.options = options;
  const Scene scene = BenchScene();
  if (progress) progress("physics");
  MeasurePhysics(scene, options, r);
  if (progress) progress("camera");
  MeasureCamera(scene, options, r);
  if (progress) progress("kinematics");
  MeasureKinematics(options, r);
  return r;
}

nlohmann::json SimBenchJson(const SimBenchResult& r) {
  const double poses = r.options.ik_poses;
  nlohmann::json j;
  j["physics_timestep_s"] = r.physics_timestep_s;
  j["physics_realtime_factor"] = r.realtime_factor();
  j["physics_realtime_factor_idle"] = r.realtime_factor_idle;
  j["physics_realtime_factor_arm_motion"] = r.realtime_factor_motion;
  j["physics_realtime_factor_grasp_trial"] = r.realtime_factor_trial;
  j["physics_steps_per_second_idle"] = r.steps_per_second_idle;
  j["grasp_trial_outcome"] = r.grasp_trial_outcome;
  j["grasp_trial_object_rise_m"] = r.grasp_trial_object_rise_m;
  j["camera_valid_points"] = r.camera_valid_points;
  j["camera_frame_ms"] = Mean(r.camera_frame_ms);
  j["camera_frame_ms_median"] = Percentile(r.camera_frame_ms, 0.5);
  j["camera_width"] = r.camera_width;
  j["camera_height"] = r.camera_height;
  j["ik_poses"] = r.options.ik_poses;
  j["ik_solve_ms_mean"] = Mean(r.ik_ms);
  j["ik_solve_ms_median"] = Percentile(r.ik_ms, 0.5);
  j["ik_solve_ms_p95"] = Percentile(r.ik_ms, 0.95);
  j["ik_success_rate"] = r.ik_successes / poses;
  j["ik_max_position_error_m"] = r.ik_max_position_error_m;
  j["ik_max_orientation_error_deg"] = Degrees(r.ik_max_orientation_error_rad);
  j["ik_limit_violations"] = r.ik_limit_violations;
  j["kdl_lma_solve_ms_mean"] = Mean(r.kdl_lma_ms);
  j["kdl_lma_success_rate"] = r.kdl_lma_successes / poses;
  j["kdl_lma_limit_violation_rate"] =
      r.kdl_lma_successes ? static_cast<double>(r.kdl_lma_limit_violations) / r.kdl_lma_successes
                          : 0.0;
  j["ik_time_ratio_vs_kdl_lma"] = Mean(r.ik_ms) / Mean(r.kdl_lma_ms);
  j["fk_us"] = r.fk_us;
  j["jacobian_us"] = r.jacobian_us;
  return j;
}

std::vector<std::string> SimBenchReport(const SimBenchResult& r) {
  const int poses = r.options.ik_poses;
  std::vector<std::ostringstream> lines(5);
  lines[0] << "physics (dt " << 1e3 * r.physics_timestep_s << " ms, one core): real-time factor "
           << r.realtime_factor_idle << "x idle, " << r.realtime_factor_motion << "x arm moving, "
           << r.realtime_factor_trial << "x grasp trial (" << r.grasp_trial_outcome << "); "
           << r.steps_per_second_idle << " steps/s idle";
  lines[1] << "camera " << r.camera_width << "x" << r.camera_height << ": "
           << Mean(r.camera_frame_ms) << " ms per frame (mean of " << r.options.camera_frames
           << ")";
  lines[2] << "IK (DLS, limits, restarts): " << Mean(r.ik_ms) << " ms mean, "
           << Percentile(r.ik_ms, 0.95) << " ms p95, success " << 100.0 * r.ik_successes / poses
           << "%, max error " << 1e3 * r.ik_max_position_error_m << " mm / "
           << Degrees(r.ik_max_orientation_error_rad) << " deg, " << r.ik_limit_violations
           << " limit violations";
  lines[3] << "KDL LMA baseline: " << Mean(r.kdl_lma_ms) << " ms mean, success "
           << 100.0 * r.kdl_lma_successes / poses << "%, " << r.kdl_lma_limit_violations
           << " of its solutions violate the limits";
  lines[4] << "FK " << r.fk_us << " us, Jacobian " << r.jacobian_us << " us";
  std::vector<std::string> out;
  for (const std::ostringstream& l : lines) out.push_back(l.str());
  return out;
}

viz::Figure SimBenchFigure(const SimBenchResult& r) {
  viz::Figure fig(1000, 420, 1, 2);
  fig.SetTitle("kgrasp bench sim");
  viz::Panel& p0 = fig.panel(0, 0);
  p0.SetTitle("physics real-time factor (goal 10x)");
  p0.Bars({0, 1, 2}, {r.realtime_factor_idle, r.realtime_factor_motion, r.realtime_factor_trial},
          0.6, viz::Palette(0));
  p0.Line({-0.5, 2.5}, {10.0, 10.0}, viz::kGrey, 1.5, "10x");
  p0.Text(-0.2, 1.0, "idle", viz::Color{1, 1, 1, 1});
  p0.Text(0.7, 1.0, "arm moving", viz::Color{1, 1, 1, 1});
  p0.Text(1.7, 1.0, "grasp trial", viz::Color{1, 1, 1, 1});
  p0.SetLabels("scenario", "simulated s per wall s");
  viz::Panel& p1 = fig.panel(0, 1);
  p1.SetTitle("IK solve time per pose");
  std::vector<double> sorted_ik = r.ik_ms, sorted_lma = r.kdl_lma_ms, ys;
  std::sort(sorted_ik.begin(), sorted_ik.end());
  std::sort(sorted_lma.begin(), sorted_lma.end());
  for (size_t i = 0; i < sorted_ik.size(); ++i)
    ys.push_back(static_cast<double>(i + 1) / sorted_ik.size());
  p1.Line(sorted_ik, ys, viz::Palette(0), 1.5, "DLS with limits");
  p1.Line(sorted_lma, ys, viz::Palette(1), 1.5, "KDL LMA (ignores limits)");
  p1.SetLabels("ms", "fraction of poses solved within");
  p1.SetLimits(0.0, 2.0 * std::max(Percentile(r.ik_ms, 0.95), Percentile(r.kdl_lma_ms, 0.95)), 0.0,
               1.02);
  return fig;
}

}  // namespace kg
