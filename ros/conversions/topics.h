#pragma once
// The names the kgrasp nodes talk over, relative (resolved in each node's
// namespace, so a launch file can remap them), and the tf frames.

namespace kg::ros_bridge {

// The hardware as its drivers present it (sim_hardware, or a real robot's).
inline constexpr const char* kCloudTopic = "camera/depth/points";            // PointCloud2
inline constexpr const char* kCameraInfoTopic = "camera/depth/camera_info";  // CameraInfo, latched
inline constexpr const char* kCameraTriggerTopic = "camera/trigger";  // std_msgs/Header: a frame
inline constexpr const char* kJointStatesTopic = "joint_states";      // JointState, the arm
inline constexpr const char* kArmCommandTopic = "arm/command";        // JointTrajectory, 1 point
inline constexpr const char* kGripperAction = "gripper/command";      // GripperCommand action
inline constexpr const char* kGripperStateTopic = "gripper/state";    // GripperState
// The lock-step simulation (sim_hardware only).
inline constexpr const char* kSimStepTopic = "sim/step";      // SimStep
inline constexpr const char* kSimResetService = "sim/reset";  // ResetEpisode
inline constexpr const char* kSimJudgeService = "sim/judge";  // JudgeEpisode
// What the kgrasp nodes publish.
inline constexpr const char* kDetectionsTopic = "detections";         // DetectionArray
inline constexpr const char* kMarkersTopic = "detection_markers";     // MarkerArray
inline constexpr const char* kEpisodeResultTopic = "episode_result";  // EpisodeResult

// tf frames.
inline constexpr const char* kWorldFrame = "world";
inline constexpr const char* kArmBaseFrame = "lwr_base_link";
inline constexpr const char* kCameraFrame = "camera_depth_optical_frame";

}  // namespace kg::ros_bridge
