#include "sim/episode/sim_episode_rig.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"

namespace kg {
namespace {

// Mean distance (m) between the model's refinement points under two poses.
double AverageDistance(const PpfModel& model, const Pose& X_a, const Pose& X_b) {
  const Eigen::Matrix3Xd p = model.refine_points().cast<double>();
  if (p.cols() == 0) return (X_a.translation() - X_b.translation()).norm();
  return ((X_a * p) - (X_b * p)).colwise().norm().mean();
}

const SimEpisodeOptions& Checked(const SimEpisodeOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid SimEpisodeOptions: ", why);
  return options;
}

}  // namespace

SimEpisodeRig::SimEpisodeRig(const Scene& scene, const SimEpisodeOptions& options,
                             std::mt19937& rng)
    : scene_(scene),
      options_(Checked(options)),
      rng_(rng),
      wall0_(std::chrono::steady_clock::now()),
      world_(scene_, KukaLwr4(options_.world.gripper.X_GF().inverse()), options_.world),
      sim_camera_(Settle(), options_.camera),
      injector_(world_, options_.fault_object, options_.faults, options_.fault_options,
                options_.fault_seed),
      camera_(sim_camera_, world_, [this](PointCloud& cloud_C) { injector_.OnFrame(cloud_C); }),
      clock_(world_) {
  if (!options_.faults.empty()) clock_.SetStepHook([this] { injector_.OnStep(); });
  t_start_ = world_.time();
}

Scene SimEpisodeRig::Settle() {
  world_.StepFor(options_.settle_time);
  // The camera renders the objects where physics holds them.
  Scene seen = scene_;
  for (int i = 0; i < world_.num_objects(); ++i) {
    X_WO_start_.push_back(world_.ObjectPose(i));
    seen.objects[i].X_WO = X_WO_start_.back();
  }
  return seen;
}

void SimEpisodeRig::OnStage(const StageRecord& s) {
  injector_.OnStage(s);
  if (s.state == EpisodeState::kSelect && options_.push && !s.failed && !push_scheduled_) {
    push_scheduled_ = true;
    const double heading = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng_);
    Push push;
    push.start = world_.time() + options_.push->delay;
    push.duration = options_.push->duration;
    push.force_W =
        options_.push->force * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
    clock_.SchedulePush(push);
  }
  std::vector<Pose> now;
  for (int i = 0; i < world_.num_objects(); ++i) now.push_back(world_.ObjectPose(i));
  if (s.state == EpisodeState::kReach) X_WO_close_ = now;
  X_WO_stage_.push_back(std::move(now));
}

SimEpisodeResult SimEpisodeRig::Finish(EpisodeResult pipeline_result, const ModelLibrary& library) {
  SimEpisodeResult out;
  out.pipeline = std::move(pipeline_result);
  const EpisodeResult& r = out.pipeline;
  out.sim_time = world_.time() - t_start_;
  out.robot_table_contact = clock_.robot_touched_table();
  out.push_deflection = clock_.push_deflection();
  out.cause = r.cause;
  out.detail = r.detail;
  out.faults_fired = injector_.fired();
  out.fault_log = injector_.log();
  // Where the objects were when the frame of the executed grasp was taken.
  const std::vector<Pose>& X_WO_seen =
      r.perception_stage >= 0 && r.perception_stage < static_cast<int>(X_WO_stage_.size())
          ? X_WO_stage_[r.perception_stage]
          : X_WO_start_;

  if (r.target >= 0) {
    const ObjectDetection& d = r.perception.detections[r.target];
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < world_.num_objects(); ++i) {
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
    const ObjectModel& model = library[d.model];
    out.true_name = scene_.objects[i].name;
    out.translation_error = (d.X_WO.translation() - X_WO_seen[i].translation()).norm();
    out.axis_error = AngleBetween(d.X_WO.linear().col(2), X_WO_seen[i].linear().col(2));
    const double diameter = model.ppf->diameter();
    bool pose_ok;
    if (model.symmetry() == Symmetry::kContinuousZ) {
      pose_ok = out.axis_error < options_.axis_tolerance &&
                out.translation_error < options_.translation_tolerance_rel * diameter;
    } else {
      pose_ok =
          AverageDistance(*model.ppf, d.X_WO, X_WO_seen[i]) < options_.add_tolerance_rel * diameter;
    }
    out.detection_correct = d.object == out.true_name && pose_ok;
    // The rise of the object's point at the executed grasp centre (its origin
    // when nothing was executed): a rim grasp may tilt the object about the
    // fingers, which lowers its origin while the grasped part came up.
    const Pose X_WO_end = world_.ObjectPose(i);
    const Eigen::Vector3d p_O =
        r.grasp ? Eigen::Vector3d(X_WO_seen[i].inverse() * r.grasp->X_WG.translation())
                : Eigen::Vector3d::Zero();
    out.object_rise = (X_WO_end * p_O).z() - (X_WO_seen[i] * p_O).z();
    out.object_on_table = world_.ObjectTableContacts(i) > 0;
    const Pose& X_close = X_WO_close_.empty() ? X_WO_end : X_WO_close_[i];
    out.moved_before_close = (X_close.translation() - X_WO_seen[i].translation()).norm();
  }

  // Ground truth over the pipeline's verdict.
  const bool selected = r.grasp.has_value();
  const double lift = selected ? r.grasp->lift_height : 0.0;
  if (r.success) {
    const bool risen = out.true_object >= 0 && out.object_rise >= options_.lifted_fraction * lift &&
                       world_.FingerContacts(out.true_object) > 0;
    out.success = risen && !out.object_on_table;
    if (!out.success) {
      std::ostringstream s;
      s.precision(3);
      s << "ground truth: ";
      if (risen) {
        s << "the object came up " << out.object_rise
          << " m at the grasp but still touches the table";
      } else {
        s << "the object rose " << out.object_rise << " m, not " << options_.lifted_fraction * lift
          << " m";
      }
      out.cause = FailureCause::kSlip;
      out.detail = s.str();
    }
  } else if (selected && !out.detection_correct) {
    out.cause = FailureCause::kWrongDetection;
    out.detail = "ground truth: the detection was wrong; the pipeline said " + r.detail;
  } else if (r.cause == FailureCause::kWrongDetection &&
             (out.moved_before_close > options_.moved_tolerance || out.robot_table_contact)) {
    out.cause = FailureCause::kCollisionBeforeClosing;
    out.detail =
        "ground truth: the object was pushed before closing; the pipeline said " + r.detail;
  }
  // The end state: the arm under its last command must come to rest.
  world_.StepFor(options_.rest_check_time);
  out.final_joint_speed = world_.arm().velocities().cwiseAbs().maxCoeff();
  out.ended_at_rest = out.final_joint_speed <= options_.rest_speed;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  return out;
}

}  // namespace kg
