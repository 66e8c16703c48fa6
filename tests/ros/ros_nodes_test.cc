// The nodes over a live roscore of the test's own (127.0.0.1, a free port,
// stopped by its pid): sim_hardware and perception answer on their topics,
// and one full grasping episode runs over ROS (sim_hardware + grasp_task)
// and succeeds. The mug and wine glass bundles are built once into the
// build tree (later runs find them up to date).

#include <gtest/gtest.h>
#include <kgrasp_msgs/DetectionArray.h>
#include <kgrasp_msgs/EpisodeResult.h>
#include <kgrasp_msgs/ResetEpisode.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Header.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <thread>

#include "learn/bundle_compiler/bundle_compiler.h"
#include "ros/conversions/topics.h"
#include "tests/ros/ros_process.h"
#include "tests/testing/test_paths.h"

namespace kg {
namespace {

namespace fs = std::filesystem;

const fs::path kNodes = KG_ROS_PACKAGE_DIR;
const fs::path kBundles = KG_ROS_TEST_BUNDLES;

class RosNodesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::create_directories(kBundles);
    for (const char* name : {"mug", "wine_glass"}) {
      CompileBundle(BundleSource::Kitchenware(name, testing::SourceDir() / "demos"), {},
                    kBundles / (std::string(name) + ".h5"));
    }
    dir_ = new fs::path(testing::FreshTempDir("ros_nodes"));
    core_ = new testing::RosCore(*dir_);
    int argc = 0;
    ros::init(argc, nullptr, "kgrasp_ros_test", ros::init_options::NoSigintHandler);
    ros::start();
  }
  static void TearDownTestSuite() {
    ros::shutdown();
    delete core_;
    delete dir_;
  }

  // Starts node `name` of the build's kgrasp_ros package with private parameters.
  std::unique_ptr<testing::ChildProcess> StartNode(const std::string& name,
                                                   std::vector<std::string> params) {
    std::vector<std::string> argv = {(kNodes / name).string(), "_bundles:=" + kBundles.string()};
    argv.insert(argv.end(), params.begin(), params.end());
    return std::make_unique<testing::ChildProcess>(argv, *dir_ / (name + ".log"));
  }

  // Spins this process's callbacks until `done` or `timeout` seconds.
  static bool SpinUntil(const std::function<bool()>& done, double timeout) {
    const auto t0 = std::chrono::steady_clock::now();
    while (!done()) {
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout)
        return false;
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
    return true;
  }

  static fs::path* dir_;
  static testing::RosCore* core_;
};
fs::path* RosNodesTest::dir_ = nullptr;
testing::RosCore* RosNodesTest::core_ = nullptr;

TEST_F(RosNodesTest, SimHardwareAndPerceptionAnswerOnTheirTopics) {
  auto sim = StartNode("sim_hardware", {"_objects:=[mug]", "_seed:=3"});
  auto perception = StartNode("perception", {});
  ros::NodeHandle nh;
  sensor_msgs::JointState::ConstPtr joints;
  sensor_msgs::PointCloud2::ConstPtr cloud;
  kgrasp_msgs::DetectionArray::ConstPtr detections;
  ros::Subscriber js = nh.subscribe<sensor_msgs::JointState>(
      ros_bridge::kJointStatesTopic, 1,
      [&](const sensor_msgs::JointState::ConstPtr& m) { joints = m; });
  ros::Subscriber cs = nh.subscribe<sensor_msgs::PointCloud2>(
      ros_bridge::kCloudTopic, 1, [&](const sensor_msgs::PointCloud2::ConstPtr& m) { cloud = m; });
  ros::Subscriber ds = nh.subscribe<kgrasp_msgs::DetectionArray>(
      ros_bridge::kDetectionsTopic, 1,
      [&](const kgrasp_msgs::DetectionArray::ConstPtr& m) { detections = m; });
  ros::Publisher trigger = nh.advertise<std_msgs::Header>(ros_bridge::kCameraTriggerTopic, 1);
  ros::ServiceClient reset =
      nh.serviceClient<kgrasp_msgs::ResetEpisode>(ros_bridge::kSimResetService);
  ASSERT_TRUE(reset.waitForExistence(ros::Duration(60))) << sim->LogText();
  ASSERT_TRUE(SpinUntil(
      [&] {
        return js.getNumPublishers() > 0 && cs.getNumPublishers() > 0 &&
               ds.getNumPublishers() > 0 && trigger.getNumSubscribers() > 0;
      },
      60))
      << sim->LogText() << perception->LogText();
  kgrasp_msgs::ResetEpisode r;
  r.request.episode = 0;
  ASSERT_TRUE(reset.call(r));
  ASSERT_TRUE(r.response.ok) << r.response.error;
  EXPECT_EQ(r.response.object, "mug");
  ASSERT_TRUE(SpinUntil([&] { return joints != nullptr; }, 10)) << sim->LogText();
  EXPECT_EQ(joints->name.size(), 7u);
  trigger.publish(std_msgs::Header());
  ASSERT_TRUE(SpinUntil([&] { return cloud != nullptr && detections != nullptr; }, 30))
      << sim->LogText() << perception->LogText();
  EXPECT_EQ(cloud->width, 640u);
  EXPECT_EQ(cloud->height, 480u);
  EXPECT_EQ(detections->header.frame_id, ros_bridge::kCameraFrame);
  EXPECT_TRUE(detections->table_found);
  ASSERT_EQ(detections->detections.size(), 1u);
  EXPECT_EQ(detections->detections[0].object, "mug");
  EXPECT_GT(detections->detections[0].score, 0.55);
  EXPECT_FALSE(detections->detections[0].cluster.empty());
  EXPECT_EQ(perception->Stop(), 0) << perception->LogText();
  EXPECT_EQ(sim->Stop(), 0) << sim->LogText();
}

TEST_F(RosNodesTest, FullEpisodeOverRosSucceeds) {
  auto sim = StartNode("sim_hardware", {"_objects:=[mug, wine_glass]", "_seed:=1"});
  ros::NodeHandle nh;
  kgrasp_msgs::EpisodeResult::ConstPtr result;
  ros::Subscriber rs = nh.subscribe<kgrasp_msgs::EpisodeResult>(
      ros_bridge::kEpisodeResultTopic, 1,
      [&](const kgrasp_msgs::EpisodeResult::ConstPtr& m) { result = m; });
  auto task = StartNode("grasp_task", {"_episodes:=1"});
  // The result arrives while grasp_task runs (it exits after the episode).
  ASSERT_TRUE(SpinUntil([&] { return result != nullptr; }, 240))
      << task->LogText() << sim->LogText();
  const int status = task->Wait(30);
  ASSERT_NE(status, -2) << "grasp_task still running:\n" << task->LogText() << sim->LogText();
  EXPECT_EQ(status, 0) << task->LogText() << sim->LogText();
  EXPECT_TRUE(result->success) << result->cause << ": " << result->detail;
  EXPECT_EQ(result->object, "mug");
  EXPECT_GT(result->cloud_to_command_ms, 0.0);
  EXPECT_GE(result->cloud_to_command_ms, result->perception_ms);
  ASSERT_FALSE(result->stages.empty());
  EXPECT_EQ(result->stages.front().state, "perceive");
  EXPECT_EQ(sim->Stop(), 0) << sim->LogText();
}

}  // namespace
}  // namespace kg
