#include "ros/sim_hardware/sim_hardware.h"

#include <kgrasp_msgs/GripperState.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>

#include <cmath>
#include <sstream>

#include "ros/conversions/cloud_conversion.h"
#include "ros/conversions/joint_state_conversion.h"
#include "ros/conversions/pose_conversion.h"
#include "ros/conversions/topics.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/reach_generator.h"

namespace kg::ros_bridge {
namespace {

// A goal is done when the fingers are within this of its width (m), or hold.
constexpr double kGoalWidthTolerance = 0.001;

std::optional<EpisodeState> ParseState(const std::string& name) {
  for (EpisodeState s :
       {EpisodeState::kPerceive, EpisodeState::kSelect, EpisodeState::kReach, EpisodeState::kClose,
        EpisodeState::kLift, EpisodeState::kHold, EpisodeState::kVerify, EpisodeState::kRecover,
        EpisodeState::kSucceeded, EpisodeState::kFailed}) {
    if (name == ToString(s)) return s;
  }
  return std::nullopt;
}

std::optional<FailureCause> ParseCause(const std::string& name) {
  if (name == ToString(FailureCause::kNone)) return FailureCause::kNone;
  for (FailureCause c : AllFailureCauses()) {
    if (name == ToString(c)) return c;
  }
  return std::nullopt;
}

geometry_msgs::TransformStamped Stamped(const Pose& X_AB, const char* parent, const char* child) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time(0);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform = ToRosTransform(X_AB);
  return t;
}

}  // namespace

bool SimHardwareOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (bundles.empty()) return fail("bundles: no folder given");
  if (objects.empty()) return fail("objects: none given");
  return true;
}

SimHardware::SimHardware(ros::NodeHandle nh, SimHardwareOptions options)
    : nh_(nh), options_(std::move(options)), library_([&] {
        std::string why;
        KG_CHECK_ARG(options_.IsValid(&why), "invalid SimHardwareOptions: ", why);
        return ModelLibrary::LoadFolder(options_.bundles);
      }()) {
  for (const std::string& name : options_.objects) {
    if (library_.Find(name) < 0)
      throw InputError(options_.bundles + ": no bundle for object '" + name + "'");
  }
  experiment_.objects = options_.objects;
  experiment_.seed = options_.seed;
  planner_ = std::make_unique<GraspPipeline>(
      library_, KukaLwr4(experiment_.episode.world.gripper.X_GF().inverse()),
      experiment_.scene.X_WB, experiment_.episode.world.gripper, MakeReachGenerator("cds"));
  nh_.setCallbackQueue(&queue_);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  joint_pub_ = nh_.advertise<sensor_msgs::JointState>(kJointStatesTopic, 10);
  gripper_pub_ = nh_.advertise<kgrasp_msgs::GripperState>(kGripperStateTopic, 10);
  cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>(kCloudTopic, 1);
  info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>(kCameraInfoTopic, 1, /*latch=*/true);
  step_sub_ = nh_.subscribe(kSimStepTopic, 100, &SimHardware::OnStep, this, hints);
  command_sub_ = nh_.subscribe(kArmCommandTopic, 100, &SimHardware::OnCommand, this, hints);
  trigger_sub_ = nh_.subscribe(kCameraTriggerTopic, 10, &SimHardware::OnTrigger, this, hints);
  reset_srv_ = nh_.advertiseService(kSimResetService, &SimHardware::OnReset, this);
  judge_srv_ = nh_.advertiseService(kSimJudgeService, &SimHardware::OnJudge, this);
  gripper_server_ = std::make_unique<actionlib::ActionServer<kgrasp_msgs::GripperCommandAction>>(
      nh_, kGripperAction, [this](GoalHandle g) { OnGoal(g); },
      [this](GoalHandle g) { OnCancel(g); }, false);
  gripper_server_->start();
  // The camera's intrinsics and the fixed frames are the experiment's in every episode.
  const CameraIntrinsics& k = experiment_.episode.camera.intrinsics;
  sensor_msgs::CameraInfo info;
  info.header.frame_id = kCameraFrame;
  info.width = k.width;
  info.height = k.height;
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
  info_pub_.publish(info);
}

SimHardware::~SimHardware() = default;

void SimHardware::Spin() {
  while (ros::ok()) SpinOnce(0.1);
}

void SimHardware::SpinOnce(double timeout) {
  queue_.callAvailable(ros::WallDuration(timeout));
  RunReadySteps();
}

bool SimHardware::OnReset(kgrasp_msgs::ResetEpisode::Request& req,
                          kgrasp_msgs::ResetEpisode::Response& res) {
  try {
    ExperimentEpisode setup = DrawExperimentEpisode(experiment_, req.episode);
    const Scene scene = RandomReachableScene(*planner_, {setup.object}, experiment_, setup.seed);
    rig_.reset();
    steps_.clear();
    active_goal_.reset();
    rng_ = setup.rng;
    rig_ = std::make_unique<SimEpisodeRig>(scene, experiment_.episode, rng_);
    std::ostringstream state;
    state << setup.rng;
    res.ok = true;
    res.object = setup.object;
    res.rng_state = state.str();
    tf_static_.sendTransform({Stamped(scene.X_WB, kWorldFrame, kArmBaseFrame),
                              Stamped(scene.X_WC, kWorldFrame, kCameraFrame)});
    PublishState();
  } catch (const std::exception& e) {
    res.ok = false;
    res.error = e.what();
  }
  return true;
}

void SimHardware::TellStages(const std::vector<kgrasp_msgs::StageTiming>& stages) {
  for (const kgrasp_msgs::StageTiming& m : stages) {
    const std::optional<EpisodeState> state = ParseState(m.state);
    if (!state) {
      ROS_ERROR("%s: unknown state '%s'", nh_.resolveName(kSimStepTopic).c_str(), m.state.c_str());
      continue;
    }
    StageRecord s;
    s.state = *state;
    s.failed = m.failed;
    s.detail = m.detail;
    s.wall_ms = m.wall_ms;
    s.clock_s = m.clock_s;
    rig_->OnStage(s);
  }
}

bool SimHardware::OnJudge(kgrasp_msgs::JudgeEpisode::Request& req,
                          kgrasp_msgs::JudgeEpisode::Response& res) {
  if (!rig_) {
    res.cause = "none";
    res.detail = "no episode: call " + nh_.resolveName(kSimResetService) + " first";
    return true;
  }
  TellStages(req.stages);
  EpisodeResult r;
  r.success = req.success;
  r.cause = ParseCause(req.cause).value_or(FailureCause::kNone);
  r.detail = req.detail;
  r.perception_stage = req.perception_stage;
  const int model = req.object.empty() ? -1 : library_.Find(req.object);
  if (model >= 0) {
    ObjectDetection d;
    d.model = model;
    d.object = req.object;
    d.X_WO = FromRosPose(req.detected_pose);
    r.perception.detections.push_back(d);
    r.target = 0;
  }
  if (req.grasp_selected) {
    SelectedGrasp g;
    g.X_WG = FromRosPose(req.grasp_pose);
    g.lift_height = req.lift_height;
    r.grasp = g;
  }
  const SimEpisodeResult out = rig_->Finish(std::move(r), library_);
  rig_.reset();
  res.success = out.success;
  res.cause = ToString(out.cause);
  res.detail = out.detail;
  res.detection_correct = out.detection_correct;
  res.object_rise = out.object_rise;
  res.ended_at_rest = out.ended_at_rest;
  return true;
}

void SimHardware::OnStep(const kgrasp_msgs::SimStep::ConstPtr& msg) { steps_.push_back(*msg); }

void SimHardware::OnCommand(const trajectory_msgs::JointTrajectory::ConstPtr& msg) {
  ++arm_commands_;
  if (!rig_) return;
  if (msg->points.empty() || msg->points.back().positions.size() != kArmDof ||
      msg->joint_names.size() != kArmDof) {
    ROS_ERROR_THROTTLE(1.0, "%s: expected one point of %d joints",
                       nh_.resolveName(kArmCommandTopic).c_str(), kArmDof);
    return;
  }
  sensor_msgs::JointState as_state;
  as_state.name = msg->joint_names;
  as_state.position = msg->points.back().positions;
  JointVector q, qd;
  std::string error;
  if (!FromJointState(as_state, q, qd, &error)) {
    ROS_ERROR_THROTTLE(1.0, "%s: %s", nh_.resolveName(kArmCommandTopic).c_str(), error.c_str());
    return;
  }
  rig_->arm().CommandPositions(q);
}

void SimHardware::OnGoal(GoalHandle goal) {
  ++gripper_goals_;
  if (!rig_) {
    goal.setRejected(kgrasp_msgs::GripperCommandResult(), "no episode");
    return;
  }
  const kgrasp_msgs::GripperCommandGoal& g = *goal.getGoal();
  Gripper& gripper = rig_->gripper();
  if (!(g.width >= 0.0 && g.width <= gripper.max_width()) || !(g.force > 0.0)) {
    goal.setRejected(kgrasp_msgs::GripperCommandResult(), "width outside [0, max] or force <= 0");
    return;
  }
  if (active_goal_) active_goal_->setCanceled(kgrasp_msgs::GripperCommandResult(), "preempted");
  goal.setAccepted();
  gripper.Move(g.width, g.force);
  active_goal_ = goal;
  goal_width_ = g.width;
}

void SimHardware::OnCancel(GoalHandle goal) {
  if (active_goal_ && *active_goal_ == goal) {
    active_goal_->setCanceled();
    active_goal_.reset();
  }
}

void SimHardware::OnTrigger(const std_msgs::Header::ConstPtr&) {
  if (!rig_) return;
  rig_->camera().Capture(frame_);
  ToRosCloud(frame_, kCameraFrame, cloud_msg_);
  cloud_msg_.header.stamp.fromSec(rig_->clock().Now());
  cloud_pub_.publish(cloud_msg_);
}

void SimHardware::RunReadySteps() {
  while (rig_ && !steps_.empty() && steps_.front().arm_commands <= arm_commands_ &&
         steps_.front().gripper_goals <= gripper_goals_) {
    const kgrasp_msgs::SimStep step = steps_.front();
    steps_.pop_front();
    TellStages(step.stages);
    rig_->clock().Advance(step.duration);
    if (active_goal_) {
      const Gripper& g = rig_->gripper();
      if (g.holding() || std::abs(g.width() - goal_width_) < kGoalWidthTolerance) {
        kgrasp_msgs::GripperCommandResult result;
        result.width = g.width();
        result.holding = g.holding();
        active_goal_->setSucceeded(result);
        active_goal_.reset();
      }
    }
    PublishState();
    // The callbacks of the next commands may be waiting already.
    queue_.callAvailable();
  }
}

void SimHardware::PublishState() {
  const ros::Time stamp = ros::Time().fromSec(rig_->clock().Now());
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  ToJointState(rig_->arm().positions(), rig_->arm().velocities(), js);
  joint_pub_.publish(js);
  kgrasp_msgs::GripperState gs;
  gs.header.stamp = stamp;
  const Gripper& g = rig_->gripper();
  gs.width = g.width();
  gs.force = g.force();
  gs.holding = g.holding();
  gs.max_width = g.max_width();
  gripper_pub_.publish(gs);
}

}  // namespace kg::ros_bridge
