#include "ros/grasp_task/grasp_task.h"

#include <kgrasp_msgs/JudgeEpisode.h>
#include <kgrasp_msgs/ResetEpisode.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <random>
#include <sstream>

#include "ros/conversions/pose_conversion.h"
#include "ros/conversions/topics.h"
#include "ros/hardware/lockstep_clock.h"
#include "ros/hardware/ros_arm.h"
#include "ros/hardware/ros_camera.h"
#include "ros/hardware/ros_gripper.h"
#include "runtime/arm/kuka_lwr4.h"
#include "runtime/common/error.h"
#include "runtime/pipeline/reach_generator.h"

namespace kg::ros_bridge {
namespace {

kgrasp_msgs::StageTiming ToStageMessage(const StageRecord& s) {
  kgrasp_msgs::StageTiming m;
  m.state = ToString(s.state);
  m.wall_ms = s.wall_ms;
  m.clock_s = s.clock_s;
  m.failed = s.failed;
  m.detail = s.detail;
  return m;
}

const GraspTaskOptions& Checked(const GraspTaskOptions& options) {
  std::string why;
  KG_CHECK_ARG(options.IsValid(&why), "invalid GraspTaskOptions: ", why);
  return options;
}

}  // namespace

bool GraspTaskOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return false;
  };
  if (bundles.empty()) return fail("bundles: no folder given");
  bool known = false;
  for (const std::string& name : ReachGeneratorNames()) known = known || name == reach;
  if (!known) return fail("reach: unknown generator '" + reach + "'");
  if (!(timeout > 0.0)) return fail("timeout must be positive");
  return true;
}

GraspTask::GraspTask(ros::NodeHandle nh, GraspTaskOptions options)
    : nh_(nh),
      options_(Checked(options)),
      library_(ModelLibrary::LoadFolder(options_.bundles)),
      link_(nh, HardwareLinkOptions{options_.timeout}) {
  result_pub_ = nh_.advertise<kgrasp_msgs::EpisodeResult>(kEpisodeResultTopic, 10, true);
  reset_client_ = nh_.serviceClient<kgrasp_msgs::ResetEpisode>(kSimResetService);
  judge_client_ = nh_.serviceClient<kgrasp_msgs::JudgeEpisode>(kSimJudgeService);
}

GraspTask::~GraspTask() = default;

TaskEpisode GraspTask::RunEpisode(int k) {
  const std::string reset_name = nh_.resolveName(kSimResetService);
  if (!reset_client_.waitForExistence(ros::Duration(options_.timeout)))
    throw InputError("no service " + reset_name);
  kgrasp_msgs::ResetEpisode reset;
  reset.request.episode = k;
  if (!reset_client_.call(reset)) throw InputError(reset_name + ": the call failed");
  if (!reset.response.ok) throw InputError(reset_name + ": " + reset.response.error);
  std::mt19937 rng;
  std::istringstream(reset.response.rng_state) >> rng;

  if (!pipeline_) {
    // The arm base where the hardware's tf puts it.
    tf2_ros::Buffer buffer;
    tf2_ros::TransformListener listener(buffer);
    std::string error;
    if (!buffer.canTransform(kWorldFrame, kArmBaseFrame, ros::Time(0),
                             ros::Duration(options_.timeout), &error)) {
      throw InputError(std::string("no transform from ") + kArmBaseFrame + " to " + kWorldFrame +
                       ": " + error);
    }
    X_WB_ = FromRosTransform(
        buffer.lookupTransform(kWorldFrame, kArmBaseFrame, ros::Time(0)).transform);
    const Wsg50Geometry gripper;
    pipeline_ = std::make_unique<GraspPipeline>(library_, KukaLwr4(gripper.X_GF().inverse()), X_WB_,
                                                gripper, MakeReachGenerator(options_.reach));
  }
  link_.BeginEpisode();
  RosCamera camera(link_);
  RosArm arm(link_, ArmKinematics(KukaLwr4(Wsg50Geometry().X_GF().inverse())), X_WB_);
  RosGripper gripper(link_);
  LockstepClock clock(link_);
  TaskEpisode e;
  e.index = k;
  e.object = reset.response.object;
  e.pipeline = pipeline_->Run(camera, arm, gripper, clock, rng,
                              [&](const StageRecord& s) { link_.NoteStage(ToStageMessage(s)); });
  e.link = link_.timings();

  const EpisodeResult& r = e.pipeline;
  kgrasp_msgs::JudgeEpisode judge;
  judge.request.stages = link_.TakeStages();
  judge.request.success = r.success;
  judge.request.cause = ToString(r.cause);
  judge.request.detail = r.detail;
  judge.request.perception_stage = r.perception_stage;
  if (r.target >= 0) {
    const ObjectDetection& d = r.perception.detections[r.target];
    judge.request.object = d.object;
    judge.request.detected_pose = ToRosPose(d.X_WO);
  }
  judge.request.grasp_selected = r.grasp.has_value();
  if (r.grasp) {
    judge.request.grasp_pose = ToRosPose(r.grasp->X_WG);
    judge.request.lift_height = r.grasp->lift_height;
  }
  const std::string judge_name = nh_.resolveName(kSimJudgeService);
  if (!judge_client_.call(judge)) throw InputError(judge_name + ": the call failed");
  e.success = judge.response.success;
  e.cause = judge.response.cause;
  e.detail = judge.response.detail;
  e.detection_correct = judge.response.detection_correct;
  result_pub_.publish(ToEpisodeMessage(e));
  return e;
}

kgrasp_msgs::EpisodeResult ToEpisodeMessage(const TaskEpisode& e) {
  kgrasp_msgs::EpisodeResult m;
  m.header.stamp = ros::Time::now();
  m.episode = e.index;
  m.success = e.success;
  m.cause = e.cause;
  m.detail = e.detail;
  const EpisodeResult& r = e.pipeline;
  if (r.target >= 0) m.object = r.perception.detections[r.target].object;
  m.perception_ms = r.perception_ms;
  m.cloud_to_command_ms = e.link.cloud_to_command_ms;
  m.ros_added_ms = e.link.ros_added_ms;
  for (const StageRecord& s : r.stages) m.stages.push_back(ToStageMessage(s));
  return m;
}

}  // namespace kg::ros_bridge
