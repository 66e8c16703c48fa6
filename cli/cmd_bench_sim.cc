// kgrasp bench sim --json FILE [--png FILE]: figures of the simulated
// hardware. Physics real-time factor with the arm (MuJoCo is single-threaded:
// one core), the camera's frame time, the limit-aware IK's solve time,
// success and accuracy against orocos KDL's LMA solver (which ignores joint
// limits), FK and Jacobian times.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_registry.h"
#include "models/kitchenware.h"
#include "runtime/arm/ik_solver.h"
#include "runtime/arm/kdl_lma_ik.h"
#include "runtime/arm/kuka_lwr4.h"
#include "sim/camera/sim_camera.h"
#include "runtime/common/atomic_file.h"
#include "runtime/common/error.h"
#include "sim/physics/grasp_trial.h"
#include "sim/scene/camera_placement.h"
#include "viz/figure.h"

namespace kg::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
  std::string json;
  std::string png;
  int ik_poses = 500;
  int camera_frames = 20;
  double physics_seconds = 10.0;
  unsigned seed = 1;
};

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

double Mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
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


int Run(const Options& opt) {
  nlohmann::json j;
  const Scene scene = BenchScene();
  const SimWorldOptions world_options;
  const ArmModel arm = KukaLwr4(world_options.gripper.X_GF().inverse());

  // Physics: the arm holding still among resting objects, the arm moving
  // (joint sinusoids), and a full grasp-and-lift trial.
  std::cerr << "[bench sim] physics\n";
  double rtf_idle = 0.0, rtf_motion = 0.0, steps_per_s = 0.0;
  {
    SimWorld world(scene, arm, world_options);
    const auto t0 = Clock::now();
    world.StepFor(opt.physics_seconds);
    const double wall = Seconds(t0, Clock::now());
    rtf_idle = opt.physics_seconds / wall;
    steps_per_s = world.steps() / wall;
  }
  {
    SimWorld world(scene, arm, world_options);
    const JointVector home = arm.home;
    const auto t0 = Clock::now();
    const int n = static_cast<int>(opt.physics_seconds / world_options.timestep);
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
    rtf_motion = world.time() / Seconds(t0, Clock::now());
  }
  GraspTrialResult trial;
  {
    SimWorld world(scene, arm, world_options);
    std::mt19937 rng(opt.seed);
    trial = RunGraspTrial(world, 0, CupSideGrasp(), GraspTrialOptions(), rng);
    if (world.warnings().total() > 0) std::cerr << "kgrasp: warning: MuJoCo raised warnings in the grasp trial\n";
  }
  const double rtf_trial = trial.sim_time / trial.wall_time;
  j["physics_timestep_s"] = world_options.timestep;
  j["physics_realtime_factor"] = std::min({rtf_idle, rtf_motion, rtf_trial});
  j["physics_realtime_factor_idle"] = rtf_idle;
  j["physics_realtime_factor_arm_motion"] = rtf_motion;
  j["physics_realtime_factor_grasp_trial"] = rtf_trial;
  j["physics_steps_per_second_idle"] = steps_per_s;
  j["grasp_trial_outcome"] = ToString(trial.outcome);
  j["grasp_trial_object_rise_m"] = trial.object_rise;

  // Camera: 640 x 480 frames of the same scene, one thread, noise on.
  std::cerr << "[bench sim] camera\n";
  std::vector<double> frame_ms;
  {
    SimCamera camera(scene);
    PointCloud cloud;
    camera.Capture(cloud);  // warm-up
    for (int f = 0; f < opt.camera_frames; ++f) {
      const auto t0 = Clock::now();
      camera.Capture(cloud);
      frame_ms.push_back(1e3 * Seconds(t0, Clock::now()));
    }
    j["camera_valid_points"] = CountValid(cloud);
  }
  j["camera_frame_ms"] = Mean(frame_ms);
  j["camera_frame_ms_median"] = Percentile(frame_ms, 0.5);
  j["camera_width"] = 640;
  j["camera_height"] = 480;

  // IK: random reachable poses (FK of random joint vectors inside the
  // limits), solved from the home configuration.
  std::cerr << "[bench sim] kinematics\n";
  const IkSolver ik{ArmKinematics(arm)};
  const ArmKinematics& kin = ik.kinematics();
  KdlLmaIk lma(arm);
  std::mt19937 rng(opt.seed);
  std::vector<Pose> targets;
  std::vector<JointVector> sample_q;
  for (int t = 0; t < opt.ik_poses; ++t) {
    JointVector q;
    for (int i = 0; i < kArmDof; ++i) {
      q[i] = std::uniform_real_distribution<double>(arm.limits.lower[i], arm.limits.upper[i])(rng);
    }
    sample_q.push_back(q);
    targets.push_back(kin.ToolPose(q));
  }
  std::vector<double> ik_ms, lma_ms;
  int ik_ok = 0, ik_violations = 0, lma_ok = 0, lma_violations = 0;
  double max_pos = 0.0, max_rot = 0.0;
  for (const Pose& X : targets) {
    auto t0 = Clock::now();
    const IkResult r = ik.Solve(X, arm.home, rng);
    ik_ms.push_back(1e3 * Seconds(t0, Clock::now()));
    if (r.success()) {
      ++ik_ok;
      const Pose Xr = kin.ToolPose(r.q);
      max_pos = std::max(max_pos, (Xr.translation() - X.translation()).norm());
      max_rot = std::max(max_rot, RotationAngle(Xr.linear(), X.linear()));
      ik_violations += kin.WithinLimits(r.q) ? 0 : 1;
    }
    JointVector q_lma;
    t0 = Clock::now();
    const bool ok = lma.Solve(X, arm.home, q_lma);
    lma_ms.push_back(1e3 * Seconds(t0, Clock::now()));
    if (ok) {
      ++lma_ok;
      lma_violations += kin.WithinLimits(q_lma) ? 0 : 1;
    }
  }
  j["ik_poses"] = opt.ik_poses;
  j["ik_solve_ms_mean"] = Mean(ik_ms);
  j["ik_solve_ms_median"] = Percentile(ik_ms, 0.5);
  j["ik_solve_ms_p95"] = Percentile(ik_ms, 0.95);
  j["ik_success_rate"] = static_cast<double>(ik_ok) / opt.ik_poses;
  j["ik_max_position_error_m"] = max_pos;
  j["ik_max_orientation_error_deg"] = max_rot * 180.0 / M_PI;
  j["ik_limit_violations"] = ik_violations;
  j["kdl_lma_solve_ms_mean"] = Mean(lma_ms);
  j["kdl_lma_success_rate"] = static_cast<double>(lma_ok) / opt.ik_poses;
  j["kdl_lma_limit_violation_rate"] = lma_ok ? static_cast<double>(lma_violations) / lma_ok : 0.0;
  j["ik_time_ratio_vs_kdl_lma"] = Mean(ik_ms) / Mean(lma_ms);
  {
    const int reps = 20000;
    volatile double sink = 0.0;  // keeps the timed calls from being optimised away
    auto t0 = Clock::now();
    for (int r = 0; r < reps; ++r) sink = sink + kin.ToolPose(sample_q[r % sample_q.size()]).translation().x();
    j["fk_us"] = 1e6 * Seconds(t0, Clock::now()) / reps;
    t0 = Clock::now();
    for (int r = 0; r < reps; ++r) sink = sink + kin.ToolJacobian(sample_q[r % sample_q.size()])(0, 0);
    j["jacobian_us"] = 1e6 * Seconds(t0, Clock::now()) / reps;
  }

  std::cout << "physics (dt " << 1e3 * world_options.timestep << " ms, one core): real-time factor " << rtf_idle
            << "x idle, " << rtf_motion << "x arm moving, " << rtf_trial << "x grasp trial (" << ToString(trial.outcome)
            << "); " << steps_per_s << " steps/s idle\n"
            << "camera 640x480: " << Mean(frame_ms) << " ms per frame (mean of " << opt.camera_frames << ")\n"
            << "IK (DLS, limits, restarts): " << Mean(ik_ms) << " ms mean, " << Percentile(ik_ms, 0.95)
            << " ms p95, success " << 100.0 * ik_ok / opt.ik_poses << "%, max error " << 1e3 * max_pos << " mm / "
            << max_rot * 180.0 / M_PI << " deg, " << ik_violations << " limit violations\n"
            << "KDL LMA baseline: " << Mean(lma_ms) << " ms mean, success " << 100.0 * lma_ok / opt.ik_poses
            << "%, " << lma_violations << " of its solutions violate the limits\n"
            << "FK " << j["fk_us"].get<double>() << " us, Jacobian " << j["jacobian_us"].get<double>() << " us\n";

  if (!opt.png.empty()) {
    viz::Figure fig(1000, 420, 1, 2);
    fig.SetTitle("kgrasp bench sim");
    viz::Panel& p0 = fig.panel(0, 0);
    p0.SetTitle("physics real-time factor (goal 10x)");
    p0.Bars({0, 1, 2}, {rtf_idle, rtf_motion, rtf_trial}, 0.6, viz::Palette(0));
    p0.Line({-0.5, 2.5}, {10.0, 10.0}, viz::kGrey, 1.5, "10x");
    p0.Text(-0.2, 1.0, "idle", viz::Color{1, 1, 1, 1});
    p0.Text(0.7, 1.0, "arm moving", viz::Color{1, 1, 1, 1});
    p0.Text(1.7, 1.0, "grasp trial", viz::Color{1, 1, 1, 1});
    p0.SetLabels("scenario", "simulated s per wall s");
    viz::Panel& p1 = fig.panel(0, 1);
    p1.SetTitle("IK solve time per pose");
    std::vector<double> xs_ik, xs_lma, ys;
    std::vector<double> sorted_ik = ik_ms, sorted_lma = lma_ms;
    std::sort(sorted_ik.begin(), sorted_ik.end());
    std::sort(sorted_lma.begin(), sorted_lma.end());
    for (size_t i = 0; i < sorted_ik.size(); ++i) ys.push_back(static_cast<double>(i + 1) / sorted_ik.size());
    p1.Line(sorted_ik, ys, viz::Palette(0), 1.5, "DLS with limits");
    p1.Line(sorted_lma, ys, viz::Palette(1), 1.5, "KDL LMA (ignores limits)");
    p1.SetLabels("ms", "fraction of poses solved within");
    p1.SetLimits(0.0, 2.0 * std::max(Percentile(ik_ms, 0.95), Percentile(lma_ms, 0.95)), 0.0, 1.02);
    WriteFileAtomically(opt.png, fig.EncodePng());
  }
  if (!opt.json.empty()) WriteFileAtomically(opt.json, j.dump(2) + "\n");
  return 0;
}

const Registrar kReg("bench sim",
                     "Simulated hardware figures: physics real-time factor with the arm, camera frame time, IK "
                     "time and accuracy (vs KDL LMA)",
                     [](CLI::App& app) -> RunFn {
                       auto opt = std::make_shared<Options>();
                       app.add_option("--json", opt->json, "write the figures as JSON")->required();
                       app.add_option("--png", opt->png, "also write a figure (PNG)");
                       app.add_option("--ik-poses", opt->ik_poses, "random reachable poses for the IK figures")
                           ->capture_default_str()
                           ->check(CLI::PositiveNumber);
                       app.add_option("--camera-frames", opt->camera_frames, "frames timed")
                           ->capture_default_str()
                           ->check(CLI::PositiveNumber);
                       app.add_option("--physics-seconds", opt->physics_seconds, "simulated seconds per scenario")
                           ->capture_default_str()
                           ->check(CLI::PositiveNumber);
                       app.add_option("--seed", opt->seed, "seed of the random poses")->capture_default_str();
                       return [opt] { return Run(*opt); };
                     });

}  // namespace
}  // namespace kg::cli
