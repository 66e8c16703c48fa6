#pragma once
// The grasp_task node's work: episodes of the core's grasping state machine
// (runtime/pipeline/grasp_pipeline.h) run over the hardware topics
// (ros/hardware: the camera, arm, gripper and clock adapters), each result
// published on episode_result. Against the simulated hardware each episode
// begins with its ResetEpisode call (the scene and the random stream of
// `kgrasp experiment`'s episode k) and ends with its JudgeEpisode call (the
// simulation's ground truth).

#include <kgrasp_msgs/EpisodeResult.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "ros/hardware/hardware_link.h"
#include "runtime/pipeline/grasp_pipeline.h"
#include "runtime/pipeline/model_library.h"

namespace kg::ros_bridge {

struct GraspTaskOptions {
  std::string bundles;        // folder of model bundles (every *.h5 is loaded)
  std::string reach = "cds";  // reach generator: cds (the paper's) or line
  double timeout = 30.0;      // s of wall time a wait for the hardware may take
  bool IsValid(std::string* error) const;
};

// One episode as the task saw it and the simulation judged it.
struct TaskEpisode {
  int index = 0;
  std::string object;         // placed by the simulation
  EpisodeResult pipeline;     // the core's result
  bool success = false;       // ground truth
  std::string cause, detail;  // after the ground-truth checks
  bool detection_correct = false;
  LinkTimings link;  // cloud arrival to first command, conversion
};

class GraspTask {
 public:
  // Loads the bundles and connects to the hardware (HardwareLink). Throws
  // kg::ArgumentError for invalid options, kg::InputError for a bad bundle
  // folder or hardware that does not answer.
  GraspTask(ros::NodeHandle nh, GraspTaskOptions options);
  ~GraspTask();
  // Runs episode k against the simulated hardware and publishes its result.
  // Throws kg::InputError when the simulation refuses the reset or does not
  // answer.
  TaskEpisode RunEpisode(int k);

 private:
  ros::NodeHandle nh_;
  GraspTaskOptions options_;
  ModelLibrary library_;
  HardwareLink link_;
  std::unique_ptr<GraspPipeline> pipeline_;  // built at the first episode (X_WB from tf)
  Pose X_WB_ = Pose::Identity();             // the arm base in the world, from tf
  ros::Publisher result_pub_;
  ros::ServiceClient reset_client_, judge_client_;
};

// The message of an episode.
kgrasp_msgs::EpisodeResult ToEpisodeMessage(const TaskEpisode& episode);

}  // namespace kg::ros_bridge
