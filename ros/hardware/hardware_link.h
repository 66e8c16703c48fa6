#pragma once
// The controller's end of the hardware topics (topics.h): the latest joint
// state, gripper state and camera frame as the drivers published them, the
// arm command and gripper goal publishers, and, against the lock-step
// simulation, the step requests. Everything runs on one callback queue,
// spun by the waiting calls here, so the controller is single-threaded and
// sees the messages in the order they came. RosCamera, RosArm, RosGripper
// and LockstepClock put this behind the core's hardware interfaces.
//
// Lock step: the simulated hardware lets time pass only when asked
// (Step), after it has taken every arm command and gripper goal sent so far
// (the counts travel with the request: messages on different topics may
// arrive in any order). A real robot's drivers run on their own clock; its
// controller would wait for the next joint state instead.

#include <actionlib/client/simple_action_client.h>
#include <kgrasp_msgs/GripperCommandAction.h>
#include <kgrasp_msgs/GripperState.h>
#include <kgrasp_msgs/StageTiming.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "runtime/geometry/point_cloud.h"
#include "runtime/geometry/pose.h"
#include "runtime/hardware/arm.h"
#include "runtime/hardware/camera.h"

namespace kg::ros_bridge {

struct HardwareLinkOptions {
  double timeout = 10.0;  // s of wall time any wait may take before it is an error
};

// Wall-clock figures of one episode over ROS.
struct LinkTimings {
  double cloud_to_command_ms = -1;  // the arrival (receipt by the transport) of the last cloud
                                    // before the episode's first arm command, to that command
                                    // (< 0: no command)
  // Of it, the time ROS adds: from the receipt to the frame handed to the
  // core (callback dispatch, deserialisation, conversion, tf), plus the
  // gripper goals and the arm command sent until then (the rest is the
  // core's: perception, selection, the reach's start).
  double ros_added_ms = -1;
  double dispatch_ms = 0;    // of it, the receipt to the callback (deserialisation, scheduling)
  double conversion_ms = 0;  // PointCloud2 -> kg::PointCloud of that cloud
  int frames = 0;            // clouds received in the episode
};

class HardwareLink {
 public:
  // Subscribes and advertises in `nh`'s namespace on its own callback queue,
  // and connects the gripper action client. Throws kg::InputError when the
  // hardware does not answer within options.timeout (no joint state,
  // gripper state, camera info or gripper action server).
  explicit HardwareLink(ros::NodeHandle nh, HardwareLinkOptions options = {});

  // Starts a new episode's bookkeeping (timings, pending stages) and waits
  // for a fresh joint and gripper state (the hardware was reset).
  void BeginEpisode();

  // --- arm
  const JointVector& positions() const { return q_; }
  const JointVector& velocities() const { return qd_; }
  void CommandArm(const JointVector& q);
  // --- gripper
  void SendGripperGoal(double width, double force);
  const kgrasp_msgs::GripperState& gripper() const { return gripper_state_; }
  // --- camera
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  // X_WC from tf at the last frame (world <- the cloud's frame).
  const Pose& camera_pose() const { return X_WC_; }
  // Asks for a frame (the trigger; a streaming camera ignores it) and waits
  // for the next cloud; converts it into `cloud`.
  void Capture(PointCloud& cloud);
  // --- time
  double now() const { return now_; }  // s, the hardware's clock (the joint state's stamp)
  // Lets `dt` seconds pass (lock step) and waits for the state after them.
  void Step(double dt);
  // A state of the pipeline ended: told to the simulation with the next step.
  void NoteStage(const kgrasp_msgs::StageTiming& stage) { pending_stages_.push_back(stage); }
  // The stages not yet told (and forgets them).
  std::vector<kgrasp_msgs::StageTiming> TakeStages();

  const LinkTimings& timings() const { return timings_; }
  ros::CallbackQueue& queue() { return queue_; }

 private:
  void OnJointState(const sensor_msgs::JointState::ConstPtr& msg);
  void OnGripperState(const kgrasp_msgs::GripperState::ConstPtr& msg);
  void OnCloud(const ros::MessageEvent<const sensor_msgs::PointCloud2>& event);
  void OnCameraInfo(const sensor_msgs::CameraInfo::ConstPtr& msg);

  ros::NodeHandle nh_;
  HardwareLinkOptions options_;
  ros::CallbackQueue queue_;
  ros::Subscriber joint_sub_, gripper_sub_, cloud_sub_, info_sub_;
  ros::Publisher command_pub_, trigger_pub_, step_pub_;
  std::unique_ptr<actionlib::SimpleActionClient<kgrasp_msgs::GripperCommandAction>> gripper_client_;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  JointVector q_ = JointVector::Zero(), qd_ = JointVector::Zero();
  double now_ = 0.0;
  std::uint64_t joint_states_ = 0, gripper_states_ = 0;
  double gripper_stamp_ = 0.0;
  kgrasp_msgs::GripperState gripper_state_;
  CameraIntrinsics intrinsics_;
  bool have_info_ = false;
  Pose X_WC_ = Pose::Identity();
  sensor_msgs::PointCloud2::ConstPtr cloud_;  // the last cloud, until Capture takes it
  double cloud_receipt_s_ = -1.0;  // system time the transport received the last cloud (< 0: none)
  double callback_s_ = -1.0;       // system time the last cloud's callback ran
  double dispatch_ms_ = 0.0;       // the last cloud's receipt to its callback
  double conversion_ms_ = 0.0;     // the last cloud's conversion
  double frame_ms_ = 0.0;          // the last cloud's receipt to its frame handed to the core
  double calls_ms_ = 0.0;          // sending goals and commands since that frame
  std::uint64_t arm_commands_ = 0, gripper_goals_ = 0;
  std::vector<kgrasp_msgs::StageTiming> pending_stages_;
  LinkTimings timings_;
};

}  // namespace kg::ros_bridge
