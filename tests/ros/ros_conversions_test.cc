// Message conversions round-trip: clouds (organised with missing returns,
// unorganised, float64 fields, foreign layouts), poses and joint states;
// malformed messages are refused with the topic named.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "ros/conversions/cloud_conversion.h"
#include "ros/conversions/joint_state_conversion.h"
#include "ros/conversions/pose_conversion.h"
#include "runtime/common/error.h"

namespace kg::ros_bridge {
namespace {

PointCloud RandomCloud(int width, int height, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  PointCloud c;
  c.width = width;
  c.height = height;
  c.points.resize(3, width * height);
  for (int i = 0; i < width * height; ++i) {
    c.points.col(i) = Eigen::Vector3f(u(rng), u(rng), u(rng));
    if (i % 7 == 3) c.points.col(i).setConstant(std::numeric_limits<float>::quiet_NaN());
  }
  return c;
}

// Equal as clouds: same shape, same finite points, NaN where NaN.
void ExpectSameCloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.size(), b.size());
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.valid(i), b.valid(i)) << i;
    if (a.valid(i)) ASSERT_EQ(a.points.col(i), b.points.col(i)) << i;
  }
}

TEST(RosCloudConversion, OrganisedRoundTrip) {
  std::mt19937 rng(1);
  const PointCloud cloud = RandomCloud(64, 48, rng);
  sensor_msgs::PointCloud2 msg;
  ToRosCloud(cloud, "camera", msg);
  EXPECT_EQ(msg.width, 64u);
  EXPECT_EQ(msg.height, 48u);
  EXPECT_FALSE(msg.is_dense);
  EXPECT_EQ(msg.header.frame_id, "camera");
  PointCloud back;
  FromRosCloud(msg, "/camera/depth/points", back);
  ExpectSameCloud(cloud, back);
  EXPECT_FALSE(back.has_normals());
}

TEST(RosCloudConversion, UnorganisedRoundTrip) {
  std::mt19937 rng(2);
  const PointCloud cloud = RandomCloud(1000, 1, rng);
  sensor_msgs::PointCloud2 msg;
  ToRosCloud(cloud, "world", msg);
  PointCloud back;
  FromRosCloud(msg, "t", back);
  ExpectSameCloud(cloud, back);
  EXPECT_FALSE(back.organised());
}

TEST(RosCloudConversion, ReadsFloat64FieldsInAnyOrderWithPadding) {
  // A driver's layout: rgb first, z, y, x as float64, 40 bytes a point, rows padded.
  sensor_msgs::PointCloud2 msg;
  msg.width = 3;
  msg.height = 2;
  msg.point_step = 40;
  msg.row_step = 3 * 40 + 8;
  const char* names[3] = {"z", "y", "x"};
  for (int k = 0; k < 3; ++k) {
    sensor_msgs::PointField f;
    f.name = names[k];
    f.offset = 8 + 8 * k;
    f.datatype = sensor_msgs::PointField::FLOAT64;
    f.count = 1;
    msg.fields.push_back(f);
  }
  msg.data.assign(msg.row_step * msg.height, 0);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double xyz[3] = {r + 0.25 * c, -1.0 * c, 0.5 + r};
      unsigned char* p = msg.data.data() + r * msg.row_step + c * msg.point_step;
      for (int k = 0; k < 3; ++k) std::memcpy(p + 8 + 8 * k, &xyz[2 - k], 8);
    }
  }
  PointCloud cloud;
  FromRosCloud(msg, "t", cloud);
  ASSERT_EQ(cloud.width, 3);
  ASSERT_EQ(cloud.height, 2);
  EXPECT_FLOAT_EQ(cloud.points(0, 5), 1.5f);   // row 1, column 2: x
  EXPECT_FLOAT_EQ(cloud.points(1, 5), -2.0f);  // y
  EXPECT_FLOAT_EQ(cloud.points(2, 5), 1.5f);   // z
}

TEST(RosCloudConversion, RefusesMalformedClouds) {
  std::mt19937 rng(3);
  sensor_msgs::PointCloud2 good;
  ToRosCloud(RandomCloud(10, 1, rng), "c", good);
  PointCloud out;
  auto expect_error = [&](const sensor_msgs::PointCloud2& m, const std::string& part) {
    try {
      FromRosCloud(m, "/camera/depth/points", out);
      ADD_FAILURE() << "accepted a cloud with " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("/camera/depth/points"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  sensor_msgs::PointCloud2 m = good;
  m.fields.pop_back();
  expect_error(m, "no field z");
  m = good;
  m.data.resize(m.data.size() - 1);
  expect_error(m, "data holds");
  m = good;
  m.fields[1].datatype = sensor_msgs::PointField::UINT16;
  expect_error(m, "field y");
  m = good;
  m.is_bigendian = true;
  expect_error(m, "big-endian");
  m = good;
  m.point_step = 8;
  expect_error(m, "beyond the point step");
}

TEST(RosPoseConversion, RoundTrip) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    const Pose X = MakePose(AxisAngle(Eigen::Vector3d(n(rng), n(rng), n(rng)), n(rng)),
                            Eigen::Vector3d(n(rng), n(rng), n(rng)));
    const Pose back = FromRosPose(ToRosPose(X));
    EXPECT_LT((back.matrix() - X.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    const Pose back_t = FromRosTransform(ToRosTransform(X));
    EXPECT_LT((back_t.matrix() - X.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_TRUE(FromRosPose(geometry_msgs::Pose()).isApprox(Pose::Identity()));
  geometry_msgs::Pose bad;
  bad.position.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(FromRosPose(bad), ArgumentError);
}

TEST(RosJointStateConversion, RoundTripByName) {
  JointVector q, qd;
  for (int j = 0; j < kArmDof; ++j) {
    q[j] = 0.1 * j - 0.3;
    qd[j] = -0.05 * j;
  }
  sensor_msgs::JointState msg;
  ToJointState(q, qd, msg);
  // Another driver's order, with the gripper's joints among the arm's.
  std::swap(msg.name[0], msg.name[6]);
  std::swap(msg.position[0], msg.position[6]);
  std::swap(msg.velocity[0], msg.velocity[6]);
  msg.name.insert(msg.name.begin() + 2, "wsg50_finger_left_joint");
  msg.position.insert(msg.position.begin() + 2, 0.05);
  msg.velocity.insert(msg.velocity.begin() + 2, 0.0);
  JointVector q2, qd2;
  std::string error;
  ASSERT_TRUE(FromJointState(msg, q2, qd2, &error)) << error;
  EXPECT_EQ(q2, q);
  EXPECT_EQ(qd2, qd);
  msg.name.erase(msg.name.begin() + 4);
  msg.position.erase(msg.position.begin() + 4);
  msg.velocity.erase(msg.velocity.begin() + 4);
  EXPECT_FALSE(FromJointState(msg, q2, qd2, &error));
  EXPECT_NE(error.find("no joint"), std::string::npos) << error;
  msg.velocity.pop_back();
  EXPECT_FALSE(FromJointState(msg, q2, qd2, &error));
}

}  // namespace
}  // namespace kg::ros_bridge
