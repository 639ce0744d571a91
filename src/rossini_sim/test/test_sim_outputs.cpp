/// rostest: the outputs of the running simulated cell (sim_cell.test): the tracked skeleton arrives
/// `latency` after its measurement stamp, the ground-truth capsules are complete, and the camera cloud is
/// organized, in the optical frame, and sees the scene (finite points) with NaN where nothing is hit.
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/topics.h>

#include <gtest/gtest.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace {

constexpr double kLatency = 0.02;     ///< [s] ~latency of human_sim in sim_cell.test
constexpr double kClockStep = 0.005;  ///< [s] ~step of sim_clock in sim_cell.test

/// Waits (wall clock, serving the callbacks) until `done` holds or the timeout passes.
bool waitFor(const std::function<bool()>& done, double timeout) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
  while (ros::ok() && ros::WallTime::now() < deadline) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    if (done()) return true;
  }
  return false;
}

TEST(SimOutputs, SkeletonArrivesAfterItsLatency) {
  ros::NodeHandle nh;
  int received = 0;
  std::vector<double> delays;
  std::size_t names = 0, positions = 0;
  auto sub = nh.subscribe<rossini_msgs::HumanSkeleton>(
      rossini_ros::topics::kHumanSkeleton, 1000, [&](const rossini_msgs::HumanSkeleton::ConstPtr& msg) {
        ++received;
        delays.push_back((ros::Time::now() - msg->header.stamp).toSec());
        names = msg->names.size();
        positions = msg->positions.size();
      });
  ASSERT_TRUE(waitFor([&] { return received >= 200; }, 60.0)) << "received " << received;
  EXPECT_EQ(names, 17u);
  EXPECT_EQ(positions, 17u);
  // Delivered no earlier than the latency after the measurement (sim time). This node's own sim time
  // may lag human_sim's by one /clock step; on a loaded machine the /clock connection can fall further
  // behind the skeleton connection for a moment, so the median delay is asserted, not every delay.
  std::nth_element(delays.begin(), delays.begin() + delays.size() / 2, delays.end());
  EXPECT_GE(delays[delays.size() / 2], kLatency - kClockStep - 1e-6);
}

TEST(SimOutputs, GroundTruthCapsulesAreComplete) {
  ros::NodeHandle nh;
  rossini_msgs::CapsuleArray::ConstPtr latest;
  auto sub =
      nh.subscribe<rossini_msgs::CapsuleArray>(rossini_ros::topics::kGroundTruthHuman, 10,
                                               [&](const rossini_msgs::CapsuleArray::ConstPtr& msg) { latest = msg; });
  ASSERT_TRUE(waitFor([&] { return latest != nullptr; }, 60.0));
  EXPECT_TRUE(latest->valid);
  EXPECT_EQ(latest->header.frame_id, "world");
  ASSERT_EQ(latest->capsules.size(), 12u);
  for (const auto& c : latest->capsules) {
    EXPECT_EQ(c.owner, rossini_msgs::Capsule::OWNER_HUMAN);
    EXPECT_GT(c.radius, 0.0);
  }
}

TEST(SimOutputs, CameraCloudIsOrganizedAndSeesTheScene) {
  ros::NodeHandle nh;
  sensor_msgs::PointCloud2::ConstPtr cloud;
  auto sub =
      nh.subscribe<sensor_msgs::PointCloud2>(rossini_ros::topics::cameraPoints("cam_north"), 2,
                                             [&](const sensor_msgs::PointCloud2::ConstPtr& msg) { cloud = msg; });
  ASSERT_TRUE(waitFor([&] { return cloud != nullptr; }, 60.0));
  EXPECT_EQ(cloud->header.frame_id, rossini_ros::topics::cameraFrame("cam_north"));
  EXPECT_EQ(cloud->width, 320u);
  EXPECT_EQ(cloud->height, 240u);
  EXPECT_FALSE(cloud->is_dense);
  int finite = 0, nan = 0;
  for (sensor_msgs::PointCloud2ConstIterator<float> x(*cloud, "x"), y(*cloud, "y"), z(*cloud, "z"); x != x.end();
       ++x, ++y, ++z) {
    if (std::isfinite(*z)) {
      ++finite;
      EXPECT_GT(*z, 0.3f - 0.05f);  // min_range of the cell, plus the noise
      EXPECT_LT(*z, 8.0f + 0.2f);
    } else {
      ++nan;
      EXPECT_TRUE(std::isnan(*x) && std::isnan(*y));
    }
  }
  EXPECT_GT(finite, 10000);  // floor, table, robot
  EXPECT_GT(nan, 0);         // sky above the cell bounds
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sim_outputs");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
