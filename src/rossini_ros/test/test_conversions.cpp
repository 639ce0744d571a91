// rossini_ros conversions, without a master: the one JointState rule, capsule messages to and from core
// capsules, capsule markers, PointCloud2 to world points.
#include "rossini_ros/capsules.h"
#include "rossini_ros/joint_state.h"
#include "rossini_ros/point_cloud.h"

#include <sensor_msgs/point_cloud2_iterator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

using rossini_ros::JointReading;

namespace {

const std::vector<std::string> kChain = {"j1", "j2", "j3"};

sensor_msgs::JointState message() {
  sensor_msgs::JointState m;
  m.name = {"other", "j3", "j1", "j2"};  // another robot's joint first, ours out of order
  m.position = {9.0, 0.3, 0.1, 0.2};
  m.velocity = {9.0, -0.3, -0.1, -0.2};
  return m;
}

}  // namespace

TEST(ReadJoints, ReadsTheChainInItsOwnOrder) {
  const JointReading r = rossini_ros::readJoints(message(), kChain);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.q, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(r.q_dot, Eigen::Vector3d(-0.1, -0.2, -0.3));
}

TEST(ReadJoints, WithoutVelocitiesQDotIsEmpty) {
  sensor_msgs::JointState m = message();
  m.velocity.clear();
  const JointReading r = rossini_ros::readJoints(m, kChain);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.q.size(), 3);
  EXPECT_EQ(r.q_dot.size(), 0);
}

TEST(ReadJoints, AMessageWithoutOneOfOurJointsIsAnotherRobots) {
  sensor_msgs::JointState m = message();
  m.name[1] = "k3";
  const JointReading r = rossini_ros::readJoints(m, kChain);
  EXPECT_EQ(r.status, JointReading::Status::OtherRobot);
  EXPECT_TRUE(r.error.empty());
}

TEST(ReadJoints, MalformedMessagesAreRefusedWithTheReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(sensor_msgs::JointState&)> spoil;
    std::string says;
  };
  const std::vector<Case> cases = {
      {[](sensor_msgs::JointState& m) { m.position.pop_back(); }, "3 positions for 4 names"},
      {[](sensor_msgs::JointState& m) { m.position.clear(); }, "0 positions for 4 names"},
      {[](sensor_msgs::JointState& m) { m.velocity.pop_back(); }, "3 velocities for 4 names"},
      {[&](sensor_msgs::JointState& m) { m.position[2] = nan; }, "position of j1 is not finite"},
      {[&](sensor_msgs::JointState& m) { m.position[1] = inf; }, "position of j3 is not finite"},
      {[&](sensor_msgs::JointState& m) { m.velocity[3] = nan; }, "velocity of j2 is not finite"},
  };
  for (const auto& c : cases) {
    sensor_msgs::JointState m = message();
    c.spoil(m);
    const JointReading r = rossini_ros::readJoints(m, kChain);
    EXPECT_EQ(r.status, JointReading::Status::Malformed) << c.says;
    EXPECT_NE(r.error.find(c.says), std::string::npos) << r.error;
  }
  // Another robot's NaN is not ours to judge.
  sensor_msgs::JointState m = message();
  m.position[0] = nan;
  EXPECT_TRUE(rossini_ros::readJoints(m, kChain).ok());
}

TEST(Capsules, RoundTripAndOwnerFilter) {
  const rossini_core::Capsule c{{1, 2, 3}, {4, 5, 6}, 0.1};
  const rossini_msgs::Capsule msg =
      rossini_ros::toMsg(c, {0.5, 0.0, -0.5}, "l_forearm", rossini_msgs::Capsule::OWNER_HUMAN);
  EXPECT_EQ(msg.id, "l_forearm");
  const rossini_core::Capsule back = rossini_ros::fromMsg(msg);
  EXPECT_EQ(back.a, c.a);
  EXPECT_EQ(back.b, c.b);
  EXPECT_EQ(back.radius, c.radius);
  EXPECT_EQ(rossini_ros::velocityOf(msg), rossini_core::Vec3(0.5, 0.0, -0.5));
  rossini_msgs::CapsuleArray array;
  array.capsules = {msg, rossini_ros::toMsg(c, {}, "arm/forearm_link", rossini_msgs::Capsule::OWNER_ROBOT), msg};
  const auto human = rossini_ros::capsulesOf(array, rossini_msgs::Capsule::OWNER_HUMAN);
  EXPECT_EQ(human.capsules.size(), 2u);
  EXPECT_EQ(human.velocities.size(), 2u);
  EXPECT_EQ(rossini_ros::capsulesOf(array, rossini_msgs::Capsule::OWNER_ROBOT).capsules.size(), 1u);
}

TEST(CapsuleMarkers, ACylinderBetweenTwoSpheresColouredByOwner) {
  rossini_msgs::CapsuleArray array;
  array.header.frame_id = "world";
  array.valid = true;
  array.capsules = {rossini_ros::toMsg({{1, 0, 0}, {1, 0.5, 0}, 0.1}, {}, "h", rossini_msgs::Capsule::OWNER_HUMAN),
                    rossini_ros::toMsg({{0, 0, 1}, {0, 0, 1}, 0.05}, {}, "r", rossini_msgs::Capsule::OWNER_ROBOT)};
  auto markers = rossini_ros::capsuleMarkers(array, "shells").markers;
  ASSERT_EQ(markers.size(), 6u);  // DELETEALL, 2 spheres + cylinder, 2 spheres (a point capsule has no cylinder)
  EXPECT_EQ(markers[0].action, visualization_msgs::Marker::DELETEALL);
  EXPECT_EQ(markers[1].type, visualization_msgs::Marker::SPHERE);
  EXPECT_DOUBLE_EQ(markers[1].scale.x, 0.2);
  const auto& cylinder = markers[3];
  EXPECT_EQ(cylinder.type, visualization_msgs::Marker::CYLINDER);
  EXPECT_DOUBLE_EQ(cylinder.scale.z, 0.5);
  EXPECT_DOUBLE_EQ(cylinder.pose.position.y, 0.25);
  EXPECT_NEAR(cylinder.pose.orientation.x, -std::sqrt(0.5), 1e-9);  // z onto +y: -90 deg about x
  EXPECT_NEAR(cylinder.pose.orientation.w, std::sqrt(0.5), 1e-9);
  EXPECT_GT(markers[1].color.g, markers[1].color.b);  // human: green
  EXPECT_GT(markers[4].color.b, markers[4].color.g);  // robot: blue
  for (std::size_t i = 1; i < markers.size(); ++i) EXPECT_EQ(markers[i].header.frame_id, "world");

  markers = rossini_ros::capsuleMarkers(array, "shells", rossini_ros::Rgba{1.0f, 0.5f, 0.1f, 0.4f}).markers;
  EXPECT_FLOAT_EQ(markers[4].color.r, 1.0f);
  array.valid = false;
  markers = rossini_ros::capsuleMarkers(array, "shells", rossini_ros::Rgba{1.0f, 0.5f, 0.1f, 0.4f}).markers;
  EXPECT_FLOAT_EQ(markers[1].color.r, markers[1].color.g);  // invalid: grey
}

namespace {
sensor_msgs::PointCloud2 xyzCloud(std::size_t n) {
  sensor_msgs::PointCloud2 c;
  c.header.frame_id = "cam_a_optical_frame";
  sensor_msgs::PointCloud2Modifier mod(c);
  mod.setPointCloud2FieldsByString(1, "xyz");
  mod.resize(n);
  sensor_msgs::PointCloud2Iterator<float> it(c, "x");
  for (std::size_t i = 0; i < n; ++i, ++it) {
    it[0] = static_cast<float>(i);
    it[1] = 0.0f;
    it[2] = 1.0f;
  }
  return c;
}
}  // namespace

TEST(CloudConversion, TransformsThePoints) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(1.0, 2.0, 3.0);
  const auto pts = rossini_ros::toWorldPoints(xyzCloud(3), T, "cam_a");
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_FLOAT_EQ(pts[2].x(), 3.0f);
  EXPECT_FLOAT_EQ(pts[2].y(), 2.0f);
  EXPECT_FLOAT_EQ(pts[2].z(), 4.0f);
}

TEST(CloudConversion, EmptyCloudAndWrongFieldsAreErrorsNamingCameraAndFrame) {
  const auto expectError = [](const sensor_msgs::PointCloud2& c, const std::string& what) {
    try {
      rossini_ros::toWorldPoints(c, Eigen::Isometry3d::Identity(), "cam_a");
      ADD_FAILURE() << "no error for " << what;
    } catch (const rossini_ros::CloudError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("camera cam_a"), std::string::npos) << msg;
      EXPECT_NE(msg.find("cam_a_optical_frame"), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  expectError(xyzCloud(0), "empty");
  sensor_msgs::PointCloud2 no_z = xyzCloud(4);
  no_z.fields.pop_back();
  expectError(no_z, "no field 'z'");
  sensor_msgs::PointCloud2 wrong = xyzCloud(4);
  wrong.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  expectError(wrong, "not one FLOAT32");
  sensor_msgs::PointCloud2 short_data = xyzCloud(4);
  short_data.data.resize(10);
  expectError(short_data, "data size");
}
