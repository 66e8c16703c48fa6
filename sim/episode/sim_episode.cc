#include "sim/episode/sim_episode.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"
#include "sim/episode/live_camera.h"

namespace kg {
namespace {

// Mean distance (m) between the model's refinement points under two poses.
double AverageDistance(const PpfModel& model, const Pose& X_a, const Pose& X_b) {
  const Eigen::Matrix3Xd p = model.refine_points().cast<double>();
  if (p.cols() == 0) return (X_a.translation() - X_b.translation()).norm();
  return ((X_a * p) - (X_b * p)).colwise().norm().mean();
}

}  // namespace

bool SimEpisodeOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (!world.IsValid(&why)) return fail("world: " + why);
  if (!camera.IsValid(&why)) return fail("camera: " + why);
  if (!(settle_time >= 0.0)) return fail("settle_time must not be negative");
  if (push && (!(push->delay >= 0.0) || !(push->duration >= 0.0) || !std::isfinite(push->force))) {
    return fail("push delay and duration must not be negative, force finite");
  }
  if (!(lifted_fraction > 0.0 && lifted_fraction <= 1.0))
    return fail("lifted_fraction must be in (0, 1]");
  if (!(axis_tolerance > 0.0) || !(translation_tolerance_rel > 0.0) || !(add_tolerance_rel > 0.0) ||
      !(moved_tolerance > 0.0)) {
    return fail("ground-truth tolerances must be positive");
  }
  if (!fault_options.IsValid(&why)) return fail("fault_options: " + why);
  if (!(rest_check_time >= 0.0) || !(rest_speed > 0.0))
    return fail("rest_check_time must not be negative, rest_speed must be positive");
  return true;
}

SimEpisodeResult RunSimEpisode(const Scene& scene, GraspPipeline& pipeline,
                               const SimEpisodeOptions& options, std::mt19937& rng,
                               const StageCallback& on_stage) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid SimEpisodeOptions: ", why);
  const auto wall0 = std::chrono::steady_clock::now();
  SimWorld world(scene, KukaLwr4(options.world.gripper.X_GF().inverse()), options.world);
  world.StepFor(options.settle_time);
  // The camera renders the objects where physics holds them.
  Scene seen = scene;
  std::vector<Pose> X_WO_start;
  for (int i = 0; i < world.num_objects(); ++i) {
    X_WO_start.push_back(world.ObjectPose(i));
    seen.objects[i].X_WO = X_WO_start.back();
  }
  SimCamera sim_camera(seen, options.camera);
  FaultInjector injector(world, options.fault_object, options.faults, options.fault_options,
                         options.fault_seed);
  LiveCamera camera(sim_camera, world, [&](PointCloud& cloud_C) { injector.OnFrame(cloud_C); });
  SimClock clock(world);
  if (!options.faults.empty()) clock.SetStepHook([&] { injector.OnStep(); });
  const double t_start = world.time();

  std::vector<std::vector<Pose>> X_WO_stage;  // the objects where each stage ended
  std::vector<Pose> X_WO_close;               // where the last reach ended
  bool push_scheduled = false;
  const StageCallback watch = [&](const StageRecord& s) {
    injector.OnStage(s);
    if (s.state == EpisodeState::kSelect && options.push && !s.failed && !push_scheduled) {
      push_scheduled = true;
      const double heading = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
      Push push;
      push.start = world.time() + options.push->delay;
      push.duration = options.push->duration;
      push.force_W =
          options.push->force * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
      clock.SchedulePush(push);
    }
    std::vector<Pose> now;
    for (int i = 0; i < world.num_objects(); ++i) now.push_back(world.ObjectPose(i));
    if (s.state == EpisodeState::kReach) X_WO_close = now;
    X_WO_stage.push_back(std::move(now));
    if (on_stage) on_stage(s);
  };
  SimEpisodeResult out;
  out.pipeline = pipeline.Run(camera, world.arm(), world.gripper(), clock, rng, watch);
  const EpisodeResult& r = out.pipeline;
  out.sim_time = world.time() - t_start;
  out.robot_table_contact = clock.robot_touched_table();
  out.push_deflection = clock.push_deflection();
  out.cause = r.cause;
  out.detail = r.detail;
  out.faults_fired = injector.fired();
  out.fault_log = injector.log();
  // Where the objects were when the frame of the executed grasp was taken.
  const std::vector<Pose>& X_WO_seen =
      r.perception_stage >= 0 && r.perception_stage < static_cast<int>(X_WO_stage.size())
          ? X_WO_stage[r.perception_stage]
          : X_WO_start;

  if (r.target >= 0) {
    const ObjectDetection& d = r.perception.detections[r.target];
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < world.num_objects(); ++i) {
      const double dist = (X_WO_seen[i].translation() - d.X_WO.translation()).norm();
      if (dist < best) {
        best = dist;
        out.true_object = i;
      }
    }
  }
  if (out.true_object >= 0) {
    const int i = out.true_object;
    const ObjectDetection& d = r.perception.detections[r.target];
    const ObjectModel& model = pipeline.library()[d.model];
    out.true_name = scene.objects[i].name;
    out.translation_error = (d.X_WO.translation() - X_WO_seen[i].translation()).norm();
    out.axis_error = AngleBetween(d.X_WO.linear().col(2), X_WO_seen[i].linear().col(2));
    const double diameter = model.ppf->diameter();
    bool pose_ok;
    if (model.symmetry() == Symmetry::kContinuousZ) {
      pose_ok = out.axis_error < options.axis_tolerance &&
                out.translation_error < options.translation_tolerance_rel * diameter;
    } else {
      pose_ok =
          AverageDistance(*model.ppf, d.X_WO, X_WO_seen[i]) < options.add_tolerance_rel * diameter;
    }
    out.detection_correct = d.object == out.true_name && pose_ok;
    // The rise of the object's point at the executed grasp centre (its origin
    // when nothing was executed): a rim grasp may tilt the object about the
    // fingers, which lowers its origin while the grasped part came up.
    const Pose X_WO_end = world.ObjectPose(i);
    const Eigen::Vector3d p_O =
        r.grasp ? Eigen::Vector3d(X_WO_seen[i].inverse() * r.grasp->X_WG.translation())
                : Eigen::Vector3d::Zero();
    out.object_rise = (X_WO_end * p_O).z() - (X_WO_seen[i] * p_O).z();
    out.object_on_table = world.ObjectTableContacts(i) > 0;
    const Pose& X_close = X_WO_close.empty() ? X_WO_end : X_WO_close[i];
    out.moved_before_close = (X_close.translation() - X_WO_seen[i].translation()).norm();
  }

  // Ground truth over the pipeline's verdict.
  const bool selected = r.grasp.has_value();
  const double lift = selected ? r.grasp->lift_height : 0.0;
  if (r.success) {
    const bool risen = out.true_object >= 0 && out.object_rise >= options.lifted_fraction * lift &&
                       world.FingerContacts(out.true_object) > 0;
    out.success = risen && !out.object_on_table;
    if (!out.success) {
      std::ostringstream s;
      s.precision(3);
      s << "ground truth: ";
      if (risen) {
        s << "the object came up " << out.object_rise
          << " m at the grasp but still touches the table";
      } else {
        s << "the object rose " << out.object_rise << " m, not " << options.lifted_fraction * lift
          << " m";
      }
      out.cause = FailureCause::kSlip;
      out.detail = s.str();
    }
  } else if (selected && !out.detection_correct) {
    out.cause = FailureCause::kWrongDetection;
    out.detail = "ground truth: the detection was wrong; the pipeline said " + r.detail;
  } else if (r.cause == FailureCause::kWrongDetection &&
             (out.moved_before_close > options.moved_tolerance || out.robot_table_contact)) {
    out.cause = FailureCause::kCollisionBeforeClosing;
    out.detail =
        "ground truth: the object was pushed before closing; the pipeline said " + r.detail;
  }
  // The end state: the arm under its last command must come to rest.
  world.StepFor(options.rest_check_time);
  out.final_joint_speed = world.arm().velocities().cwiseAbs().maxCoeff();
  out.ended_at_rest = out.final_joint_speed <= options.rest_speed;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

}  // namespace kg
