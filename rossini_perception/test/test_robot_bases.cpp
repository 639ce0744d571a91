// rostest (robot_bases.test): robot base poses from TF instead of the cell file (rossini_ros/robot_bases.h): off
// by default, the transform replaces the cell file's pose, a frame per robot by parameter, a missing transform or
// an unknown robot is an error naming what is wrong; and the safety shells nodelet (loaded with
// ~robot_base_from_tf) puts the robot's capsules where TF says its base is.
#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_ros/robot_bases.h>
#include <rossini_ros/topics.h>

#include <gtest/gtest.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace {

const std::string kDescription = ros::package::getPath("rossini_description");

rossini_core::CellDescription labCell() {
  return rossini_core::loadCell(kDescription + "/cells/lab.yaml", kDescription);
}

/// The lab arm's base as the test's TF has it: the cell file's pose moved 0.3 m in x, -0.2 m in y, 0.05 m up and
/// turned 0.25 rad about z.
Eigen::Isometry3d tfBase() {
  Eigen::Isometry3d t = labCell().robot("arm").base_pose.isometry();
  t.translation() += Eigen::Vector3d(0.3, -0.2, 0.05);
  t.linear() = Eigen::AngleAxisd(0.25, Eigen::Vector3d::UnitZ()).toRotationMatrix() * t.linear();
  return t;
}

geometry_msgs::TransformStamped stamped(const Eigen::Isometry3d& t, const std::string& parent,
                                        const std::string& child) {
  geometry_msgs::TransformStamped m = tf2::eigenToTransform(t);
  m.header.stamp = ros::Time::now();
  m.header.frame_id = parent;
  m.child_frame_id = child;
  return m;
}

std::string root(const std::string& robot) {
  return robot + "/" + rossini_core::loadRobotModel(kDescription, labCell().robot(robot).model).root_link;
}

TEST(RobotBasesFromTf, OffByDefault) {
  auto cell = labCell();
  const auto before = cell.robot("arm").base_pose;
  EXPECT_TRUE(rossini_ros::applyRobotBasesFromTf(cell, ros::NodeHandle("~off"), kDescription).empty());
  EXPECT_EQ(cell.robot("arm").base_pose.xyz, before.xyz);
  EXPECT_EQ(cell.robot("arm").base_pose.rpy, before.rpy);
}

TEST(RobotBasesFromTf, TheTransformReplacesTheCellFilesPose) {
  ros::NodeHandle pnh("~from_tf");
  pnh.setParam("robot_base_from_tf", true);
  auto cell = labCell();
  const auto log = rossini_ros::applyRobotBasesFromTf(cell, pnh, kDescription);
  ASSERT_EQ(log.size(), cell.robots.size());
  EXPECT_NE(log[0].find("world -> " + root("arm")), std::string::npos) << log[0];
  EXPECT_TRUE(cell.robot("arm").base_pose.isometry().isApprox(tfBase(), 1e-9))
      << cell.robot("arm").base_pose.xyz.transpose() << " / " << cell.robot("arm").base_pose.rpy.transpose();
}

TEST(RobotBasesFromTf, EachRobotMayNameItsFrame) {
  ros::NodeHandle pnh("~named");
  pnh.setParam("robot_base_from_tf", true);
  pnh.setParam("robot_base_frames", std::map<std::string, std::string>{{"arm", "user_cell/ur_base"}});
  auto cell = labCell();
  rossini_ros::applyRobotBasesFromTf(cell, pnh, kDescription);
  EXPECT_LT((cell.robot("arm").base_pose.xyz - Eigen::Vector3d(1.0, 2.0, 0.5)).norm(), 1e-9);
  EXPECT_LT(cell.robot("arm").base_pose.rpy.norm(), 1e-9);
}

TEST(RobotBasesFromTf, AMissingTransformIsAnErrorNamingTheFrames) {
  ros::NodeHandle pnh("~missing");
  pnh.setParam("robot_base_from_tf", true);
  pnh.setParam("robot_base_frames", std::map<std::string, std::string>{{"arm", "nowhere/base_link"}});
  pnh.setParam("tf_timeout", 0.3);
  auto cell = labCell();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    rossini_ros::applyRobotBasesFromTf(cell, pnh, kDescription);
    FAIL() << "no error without the transform";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'world'"), std::string::npos) << what;
    EXPECT_NE(what.find("'nowhere/base_link'"), std::string::npos) << what;
    EXPECT_NE(what.find("robot_base_from_tf"), std::string::npos) << what;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << "tf_timeout";
}

TEST(RobotBasesFromTf, AFrameForARobotTheCellLacksIsRefused) {
  ros::NodeHandle pnh("~unknown");
  pnh.setParam("robot_base_from_tf", true);
  pnh.setParam("robot_base_frames", std::map<std::string, std::string>{{"crane", "crane/base_link"}});
  auto cell = labCell();
  EXPECT_THROW(rossini_ros::applyRobotBasesFromTf(cell, pnh, kDescription), std::runtime_error);
}

// The shells nodelet of robot_bases.test: its robot capsules at rest are the chain's capsules at the joint state,
// placed by TF's base (not the cell file's, 0.3 m away).
TEST(RobotBasesFromTf, TheShellsPlaceTheRobotWhereTfSaysItIs) {
  ros::NodeHandle nh;
  const auto cell = labCell();
  const auto model = rossini_core::loadRobotModel(kDescription, cell.robot("arm").model);
  const auto chain = model.chain();
  std::mutex m;
  std::optional<rossini_msgs::CapsuleArray> shells;
  auto sub = nh.subscribe<rossini_msgs::CapsuleArray>(rossini_ros::topics::kRobotShells, 10,
                                                      [&](const rossini_msgs::CapsuleArray::ConstPtr& msg) {
                                                        std::lock_guard<std::mutex> lock(m);
                                                        shells = *msg;
                                                      });
  auto joints = nh.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
  const Eigen::VectorXd q = cell.robot("arm").home;
  const auto deadline = ros::WallTime::now() + ros::WallDuration(60.0);
  for (;;) {
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time::now();
    js.name = chain.jointNames();
    js.position.assign(q.data(), q.data() + q.size());
    js.velocity.assign(q.size(), 0.0);
    joints.publish(js);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::lock_guard<std::mutex> lock(m);
    if (shells && shells->capsules.size() == chain.capsules(q).size()) break;
    ASSERT_LT(ros::WallTime::now(), deadline) << "no robot shells from the nodelet";
  }
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(shells->header.frame_id, "world");
  const auto expected = chain.capsules(q);
  const Eigen::Isometry3d file_base = cell.robot("arm").base_pose.isometry();
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const auto& c = shells->capsules[i];
    const Eigen::Vector3d a(c.a.x, c.a.y, c.a.z), b(c.b.x, c.b.y, c.b.z);
    EXPECT_LT((a - tfBase() * expected[i].a).norm(), 1e-6) << c.id;
    EXPECT_LT((b - tfBase() * expected[i].b).norm(), 1e-6) << c.id;
    EXPECT_GT((a - file_base * expected[i].a).norm(), 0.2) << c.id << " is where the cell file puts it";
  }
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_robot_bases");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // Before any test (the nodelet waits for it while it loads): the arm's base and a user-named frame.
  tf2_ros::StaticTransformBroadcaster tf;
  Eigen::Isometry3d named = Eigen::Isometry3d::Identity();
  named.translation() = Eigen::Vector3d(1.0, 2.0, 0.5);
  tf.sendTransform({stamped(tfBase(), "world", root("arm")), stamped(named, "world", "user_cell/ur_base")});
  const int rc = RUN_ALL_TESTS();
  // Not a wait for a result: the tests take under a second, and a nodelet loader killed by the teardown that soon
  // after it loaded dies in bondcpp ("mutex lock failed"); staying up a little keeps the teardown clean.
  std::this_thread::sleep_for(std::chrono::seconds(3));
  return rc;
}
