#pragma once
// The simulated Xtion, LWR 4 and WSG 50 (sim/episode's SimEpisodeRig) as
// their ROS drivers would present them (topics.h): PointCloud2 frames on
// the camera topic (one per trigger) with the camera info, the arm's
// /joint_states, the joint commands' input, the gripper's action server and
// state, and tf (world -> arm base, world -> camera). A real robot's
// drivers replace this node alone.
//
// It runs in lock step: time passes only on a SimStep request, once every
// arm command and gripper goal the request counts has arrived. Each episode
// starts on a ResetEpisode call: the scene of episode k as `kgrasp
// experiment --objects ... --seed S` draws it (DrawExperimentEpisode,
// RandomReachableScene), the experiment's physics and camera settings. A
// JudgeEpisode call ends it with the simulation's ground truth
// (SimEpisodeRig::Finish).

#include <actionlib/server/action_server.h>
#include <kgrasp_msgs/GripperCommandAction.h>
#include <kgrasp_msgs/JudgeEpisode.h>
#include <kgrasp_msgs/ResetEpisode.h>
#include <kgrasp_msgs/SimStep.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/experiment/experiment.h"
#include "runtime/pipeline/grasp_pipeline.h"
#include "runtime/pipeline/model_library.h"
#include "sim/episode/sim_episode_rig.h"

namespace kg::ros_bridge {

struct SimHardwareOptions {
  std::string bundles;                                    // folder of model bundles (every *.h5)
  std::vector<std::string> objects{"mug", "wine_glass"};  // episode k places objects[k % size]
  unsigned seed = 1;                                      // the experiment's seed
  bool IsValid(std::string* error) const;
};

class SimHardware {
 public:
  // Loads the bundles and advertises everything in `nh`'s namespace. Throws
  // kg::ArgumentError for invalid options, kg::InputError for a bad bundle
  // folder or an object without a bundle.
  SimHardware(ros::NodeHandle nh, SimHardwareOptions options);
  ~SimHardware();
  // Serves until ROS shuts down.
  void Spin();
  // Serves what has arrived (for tests driving it in-process), waiting at
  // most `timeout` seconds for the first callback.
  void SpinOnce(double timeout);

 private:
  bool OnReset(kgrasp_msgs::ResetEpisode::Request& req, kgrasp_msgs::ResetEpisode::Response& res);
  bool OnJudge(kgrasp_msgs::JudgeEpisode::Request& req, kgrasp_msgs::JudgeEpisode::Response& res);
  void OnStep(const kgrasp_msgs::SimStep::ConstPtr& msg);
  void OnCommand(const trajectory_msgs::JointTrajectory::ConstPtr& msg);
  void OnTrigger(const std_msgs::Header::ConstPtr& msg);
  using GoalHandle = actionlib::ServerGoalHandle<kgrasp_msgs::GripperCommandAction>;
  void OnGoal(GoalHandle goal);
  void OnCancel(GoalHandle goal);
  // Runs the steps whose commands have all arrived.
  void RunReadySteps();
  void TellStages(const std::vector<kgrasp_msgs::StageTiming>& stages);
  void PublishState();

  ros::NodeHandle nh_;
  SimHardwareOptions options_;
  ros::CallbackQueue queue_;
  ModelLibrary library_;
  ExperimentOptions experiment_;
  std::unique_ptr<GraspPipeline> planner_;  // draws reachable scenes (RandomReachableScene)
  ros::Publisher joint_pub_, gripper_pub_, cloud_pub_, info_pub_;
  ros::Subscriber step_sub_, command_sub_, trigger_sub_;
  ros::ServiceServer reset_srv_, judge_srv_;
  std::unique_ptr<actionlib::ActionServer<kgrasp_msgs::GripperCommandAction>> gripper_server_;
  tf2_ros::StaticTransformBroadcaster tf_static_;

  std::mt19937 rng_;  // the episode's stream (the rig's push draws)
  std::unique_ptr<SimEpisodeRig> rig_;
  std::deque<kgrasp_msgs::SimStep> steps_;
  std::uint64_t arm_commands_ = 0, gripper_goals_ = 0;
  std::optional<GoalHandle> active_goal_;
  double goal_width_ = 0.0;
  PointCloud frame_;
  sensor_msgs::PointCloud2 cloud_msg_;
};

}  // namespace kg::ros_bridge
