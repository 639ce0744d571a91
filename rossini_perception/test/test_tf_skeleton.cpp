/// rostest (tf_skeleton.test): the test plays a motion-capture driver. Its frame `mocap` stands 1 m along world x,
/// yawed +90 deg; three rigid bodies (pelvis and l_wrist still, r_wrist at 0.5 m/s along mocap x) are TF frames at
/// 50 Hz. The skeleton on /sim/human/skeleton must be in world with the transformed positions (1e-6 m) and the
/// wrist's velocity in world (0, 0.5, 0) m/s (1e-4 m/s); when r_wrist's frames stop, nothing is
/// published once they are older than max_age (0.1 s); a skeleton with a frame TF does not know is never published.
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/topics.h>

#include <geometry_msgs/TransformStamped.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <vector>

namespace {

constexpr double kSpeed = 0.5;  ///< [m/s] r_wrist along mocap x
constexpr double kRate = 50.0;  ///< [Hz] of the mocap driver

const Eigen::Isometry3d kWorldFromMocap =
    Eigen::Translation3d(1.0, 0.0, 0.0) * Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ());

Eigen::Vector3d inMocap(const std::string& body, double t) {
  if (body == "pelvis") return {0.0, 0.0, 1.0};
  if (body == "l_wrist") return {0.3, 0.2, 1.1};
  return {-0.3 + kSpeed * t, 0.2, 1.1};
}

class TfSkeleton : public ::testing::Test {
 protected:
  void SetUp() override {
    sub_ = nh_.subscribe<rossini_msgs::HumanSkeleton>(rossini_ros::topics::kHumanSkeleton, 200,
                                                      [this](const rossini_msgs::HumanSkeleton::ConstPtr& m) {
                                                        std::lock_guard<std::mutex> lock(mutex_);
                                                        received_.push_back(*m);
                                                      });
    unknown_sub_ = nh_.subscribe<rossini_msgs::HumanSkeleton>(
        "/unknown/skeleton", 10, [this](const rossini_msgs::HumanSkeleton::ConstPtr&) { ++unknown_; });
    geometry_msgs::TransformStamped mocap;
    mocap.header.stamp = ros::Time::now();
    mocap.header.frame_id = "world";
    mocap.child_frame_id = "mocap";
    mocap.transform.translation.x = kWorldFromMocap.translation().x();
    const Eigen::Quaterniond q(kWorldFromMocap.linear());
    mocap.transform.rotation.x = q.x(), mocap.transform.rotation.y = q.y(), mocap.transform.rotation.z = q.z();
    mocap.transform.rotation.w = q.w();
    static_broadcaster_.sendTransform(mocap);
    spinner_.start();
    t0_ = ros::Time::now();
  }

  /// Publishes the bodies' frames at 50 Hz for `seconds` (wall), r_wrist only when `with_right`.
  void play(double seconds, bool with_right = true) {
    ros::Rate rate(kRate);
    const ros::Time end = ros::Time::now() + ros::Duration(seconds);
    while (ros::Time::now() < end) {
      const ros::Time stamp = ros::Time::now();
      std::vector<geometry_msgs::TransformStamped> frames;
      for (const std::string body : {"pelvis", "l_wrist", "r_wrist"}) {
        if (body == "r_wrist" && !with_right) continue;
        geometry_msgs::TransformStamped t;
        t.header.stamp = stamp;
        t.header.frame_id = "mocap";
        t.child_frame_id = "operator/" + body;
        const Eigen::Vector3d p = inMocap(body, (stamp - t0_).toSec());
        t.transform.translation.x = p.x(), t.transform.translation.y = p.y(), t.transform.translation.z = p.z();
        t.transform.rotation.w = 1.0;
        frames.push_back(t);
      }
      broadcaster_.sendTransform(frames);
      rate.sleep();
    }
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{1};
  ros::Subscriber sub_, unknown_sub_;
  tf2_ros::TransformBroadcaster broadcaster_;
  tf2_ros::StaticTransformBroadcaster static_broadcaster_;
  ros::Time t0_;
  std::mutex mutex_;
  std::vector<rossini_msgs::HumanSkeleton> received_;
  std::atomic<int> unknown_{0};
};

TEST_F(TfSkeleton, FramesBecomeASkeletonInWorld) {
  play(3.0);
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_GT(received_.size(), 50u) << "tf_skeleton published " << received_.size() << " skeletons in 3 s";
  int checked = 0, with_velocity = 0;
  for (const auto& m : received_) {
    EXPECT_EQ(m.header.frame_id, "world");
    ASSERT_EQ(m.names, (std::vector<std::string>{"pelvis", "l_wrist", "r_wrist"}));
    ASSERT_EQ(m.positions.size(), 3u);
    const double t = (m.header.stamp - t0_).toSec();
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Vector3d want = kWorldFromMocap * inMocap(m.names[i], t);
      EXPECT_NEAR(m.positions[i].x, want.x(), 1e-6) << m.names[i];
      EXPECT_NEAR(m.positions[i].y, want.y(), 1e-6) << m.names[i];
      EXPECT_NEAR(m.positions[i].z, want.z(), 1e-6) << m.names[i];
    }
    ++checked;
    if (m.velocities.size() == 3) {
      ++with_velocity;
      // 1e-4 m/s: the adapter differences stamps as double seconds, which at the wall clock's 1.8e9 s resolve
      // 0.24 us, up to 1e-5 of a 20 ms sample period.
      EXPECT_NEAR(m.velocities[2].x, 0.0, 1e-4);
      EXPECT_NEAR(m.velocities[2].y, kSpeed, 1e-4);  // mocap x is world y
      EXPECT_NEAR(std::hypot(m.velocities[0].x, m.velocities[0].y), 0.0, 1e-4);
    }
  }
  EXPECT_GT(with_velocity, checked / 2);
  RecordProperty("skeletons", checked);
}

TEST_F(TfSkeleton, StaleAndUnknownFramesPublishNothing) {
  play(1.0);
  play(0.2, false);  // r_wrist's frames stop: within max_age the last samples may still go out
  std::size_t before;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    before = received_.size();
  }
  play(1.0, false);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_EQ(received_.size(), before) << "published with r_wrist's frames more than max_age old";
  }
  play(1.0);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    EXPECT_GT(received_.size(), before + 20) << "r_wrist back: published again";
  }
  EXPECT_EQ(unknown_.load(), 0) << "a skeleton with the unknown frame operator/nobody was published";
  EXPECT_GT(unknown_sub_.getNumPublishers(), 0u) << "tf_skeleton_unknown is not running";
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tf_skeleton");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
