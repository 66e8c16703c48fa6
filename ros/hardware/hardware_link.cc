#include "ros/hardware/hardware_link.h"

#include <kgrasp_msgs/SimStep.h>
#include <std_msgs/Header.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <chrono>

#include "ros/conversions/cloud_conversion.h"
#include "ros/conversions/joint_state_conversion.h"
#include "ros/conversions/pose_conversion.h"
#include "ros/conversions/topics.h"
#include "ros/hardware/wait.h"
#include "runtime/common/error.h"

namespace kg::ros_bridge {
namespace {

// Sim stamps are exact to the nanosecond; a state at or after t.
constexpr double kStampSlack = 1e-7;  // s

}  // namespace

HardwareLink::HardwareLink(ros::NodeHandle nh, HardwareLinkOptions options)
    : nh_(nh), options_(options), tf_listener_(tf_buffer_) {
  nh_.setCallbackQueue(&queue_);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  joint_sub_ = nh_.subscribe(kJointStatesTopic, 10, &HardwareLink::OnJointState, this, hints);
  gripper_sub_ = nh_.subscribe(kGripperStateTopic, 10, &HardwareLink::OnGripperState, this, hints);
  cloud_sub_ = nh_.subscribe(kCloudTopic, 1, &HardwareLink::OnCloud, this, hints);
  info_sub_ = nh_.subscribe(kCameraInfoTopic, 1, &HardwareLink::OnCameraInfo, this, hints);
  command_pub_ = nh_.advertise<trajectory_msgs::JointTrajectory>(kArmCommandTopic, 10);
  trigger_pub_ = nh_.advertise<std_msgs::Header>(kCameraTriggerTopic, 1);
  step_pub_ = nh_.advertise<kgrasp_msgs::SimStep>(kSimStepTopic, 10);
  gripper_client_ =
      std::make_unique<actionlib::SimpleActionClient<kgrasp_msgs::GripperCommandAction>>(
          nh_, kGripperAction, false);
  SpinUntil(
      queue_, [&] { return gripper_client_->isServerConnected(); }, options_.timeout,
      "the gripper action server " + nh_.resolveName(kGripperAction));
  SpinUntil(
      queue_, [&] { return have_info_; }, options_.timeout,
      "camera info on " + nh_.resolveName(kCameraInfoTopic));
  // The hardware's subscribers must be connected before the first step.
  SpinUntil(
      queue_,
      [&] {
        return step_pub_.getNumSubscribers() > 0 && command_pub_.getNumSubscribers() > 0 &&
               trigger_pub_.getNumSubscribers() > 0;
      },
      options_.timeout, "subscribers of the arm command, camera trigger and sim step");
}

void HardwareLink::BeginEpisode() {
  timings_ = LinkTimings{};
  pending_stages_.clear();
  cloud_.reset();
  cloud_receipt_s_ = -1.0;
  frame_ms_ = calls_ms_ = 0.0;
  const std::uint64_t j = joint_states_, g = gripper_states_;
  SpinUntil(
      queue_, [&] { return joint_states_ > j && gripper_states_ > g; }, options_.timeout,
      "the first joint and gripper state of the episode");
}

void HardwareLink::OnJointState(const sensor_msgs::JointState::ConstPtr& msg) {
  std::string error;
  JointVector q, qd;
  if (!FromJointState(*msg, q, qd, &error)) {
    ROS_ERROR_THROTTLE(1.0, "%s: %s", nh_.resolveName(kJointStatesTopic).c_str(), error.c_str());
    return;
  }
  q_ = q;
  qd_ = qd;
  now_ = msg->header.stamp.toSec();
  ++joint_states_;
}

void HardwareLink::OnGripperState(const kgrasp_msgs::GripperState::ConstPtr& msg) {
  gripper_state_ = *msg;
  gripper_stamp_ = msg->header.stamp.toSec();
  ++gripper_states_;
}

void HardwareLink::OnCloud(const ros::MessageEvent<const sensor_msgs::PointCloud2>& event) {
  cloud_ = event.getConstMessage();
  cloud_receipt_s_ = event.getReceiptTime().toSec();
  callback_s_ = ros::WallTime::now().toSec();
  ++timings_.frames;
}

void HardwareLink::OnCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& msg) {
  intrinsics_.width = static_cast<int>(msg->width);
  intrinsics_.height = static_cast<int>(msg->height);
  intrinsics_.fx = msg->K[0];
  intrinsics_.cx = msg->K[2];
  intrinsics_.fy = msg->K[4];
  intrinsics_.cy = msg->K[5];
  have_info_ = true;
}

void HardwareLink::CommandArm(const JointVector& q) {
  const double t0 = ros::WallTime::now().toSec();
  trajectory_msgs::JointTrajectory cmd;
  const auto& names = ArmJointNames();
  cmd.joint_names.assign(names.begin(), names.end());
  cmd.points.resize(1);
  cmd.points[0].positions.assign(q.data(), q.data() + kArmDof);
  cmd.header.stamp.fromSec(now_);
  command_pub_.publish(cmd);
  ++arm_commands_;
  if (timings_.cloud_to_command_ms < 0 && cloud_receipt_s_ >= 0) {
    const double t1 = ros::WallTime::now().toSec();
    timings_.cloud_to_command_ms = 1000.0 * (t1 - cloud_receipt_s_);
    timings_.ros_added_ms = frame_ms_ + calls_ms_ + 1000.0 * (t1 - t0);
    timings_.dispatch_ms = dispatch_ms_;
    timings_.conversion_ms = conversion_ms_;
  }
}

void HardwareLink::SendGripperGoal(double width, double force) {
  const auto t0 = std::chrono::steady_clock::now();
  kgrasp_msgs::GripperCommandGoal goal;
  goal.width = width;
  goal.force = force;
  gripper_client_->sendGoal(goal);
  ++gripper_goals_;
  calls_ms_ +=
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void HardwareLink::Capture(PointCloud& cloud) {
  cloud_.reset();
  std_msgs::Header trigger;
  trigger.stamp.fromSec(now_);
  trigger_pub_.publish(trigger);
  SpinUntil(
      queue_, [&] { return cloud_ != nullptr; }, options_.timeout,
      "a point cloud on " + nh_.resolveName(kCloudTopic));
  const auto t0 = std::chrono::steady_clock::now();
  FromRosCloud(*cloud_, nh_.resolveName(kCloudTopic), cloud);
  conversion_ms_ =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const std::string& frame = cloud_->header.frame_id;
  try {
    X_WC_ =
        FromRosTransform(tf_buffer_.lookupTransform(kWorldFrame, frame, ros::Time(0)).transform);
  } catch (const tf2::TransformException& e) {
    throw InputError(nh_.resolveName(kCloudTopic) + ": no transform from " + frame + " to " +
                     kWorldFrame + ": " + e.what());
  }
  frame_ms_ = 1000.0 * (ros::WallTime::now().toSec() - cloud_receipt_s_);
  dispatch_ms_ = 1000.0 * (callback_s_ - cloud_receipt_s_);
  calls_ms_ = 0.0;
}

void HardwareLink::Step(double dt) {
  kgrasp_msgs::SimStep step;
  step.duration = dt;
  step.arm_commands = arm_commands_;
  step.gripper_goals = gripper_goals_;
  step.stages = TakeStages();
  const double target = now_ + dt - kStampSlack;
  step_pub_.publish(step);
  SpinUntil(
      queue_, [&] { return now_ >= target && gripper_stamp_ >= target; }, options_.timeout,
      "the hardware's state after a step");
}

std::vector<kgrasp_msgs::StageTiming> HardwareLink::TakeStages() {
  std::vector<kgrasp_msgs::StageTiming> out;
  out.swap(pending_stages_);
  return out;
}

}  // namespace kg::ros_bridge
