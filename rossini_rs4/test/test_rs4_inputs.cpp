// rostest with synthetic inputs (rs4_inputs.test): this test drives /clock itself (deterministic sim time),
// publishes the static TF of camera cam_nw, the arm's joint states and cam_nw clouds rendered by
// rossini_sim's DepthCameraSimulator (lab cell, robot at home, no human), and checks the fail-safe rules of
// the separation_monitor node: valid after the background; an unknown frame, a cloud without z, an empty cloud, delayed
// clouds each give valid = false, stop = true with a reason naming the camera (and frame), and recovery; a silent
// camera gives stop within the watchdog time. ~reset learns the background again (stop meanwhile); ~clear_bbx forgets
// it in a box, so that an object learned there is seen (as human) again. The voxel map is published as
// octomap_msgs/Octomap's binary map (rossini_msgs/Octomap), and decodes into the voxels the Separation counted.
#include <rossini_core/description.h>
#include <rossini_core/geometry.h>
#include <rossini_msgs/BoundingBoxQuery.h>
#include <rossini_msgs/Octomap.h>
#include <rossini_msgs/Separation.h>
#include <rossini_ros/topics.h>
#include <rossini_sim/depth_camera_simulator.h>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Empty.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

namespace {

class Rs4Inputs : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string dir = ROSSINI_DESCRIPTION_DIR;
    cell_ = rossini_core::loadCell(dir + "/cells/lab.yaml", dir);
    const auto& robot = cell_.robots.front();
    const auto model = rossini_core::loadRobotModel(dir, robot.model);
    const auto chain = model.chain();
    joints_.name = chain.jointNames();
    joints_.position.assign(robot.home.data(), robot.home.data() + robot.home.size());
    for (const auto& c : chain.capsules(robot.home))
      robot_caps_.push_back({robot.base_pose.isometry() * c.a, robot.base_pose.isometry() * c.b, c.radius});
    spec_ = cell_.cameras.front();  // cam_nw
    ASSERT_EQ(spec_.name, "cam_nw");
    rossini_sim::DepthCameraConfig config = rossini_sim::DepthCameraConfig::fromSpec(spec_);
    config.noise_stddev = 0.002;  // rossini_sim/config/depth_camera.yaml's noise: a live camera never repeats a frame
    config.noise_quadratic = 0.0025;
    camera_.emplace(config, cell_.static_geometry);
    camera_->setCapsules(robot_caps_);

    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    joint_pub_ = nh_.advertise<sensor_msgs::JointState>(rossini_ros::topics::kJointStates, 10);
    cloud_pub_ = nh_.advertise<sensor_msgs::PointCloud2>(rossini_ros::topics::cameraPoints("cam_nw"), 10);
    sep_sub_ = nh_.subscribe(rossini_ros::topics::kSeparation, 100, &Rs4Inputs::onSeparation, this);
    stop_sub_ =
        nh_.subscribe<std_msgs::Bool>(rossini_ros::topics::kSafeStop, 10, [this](const std_msgs::Bool::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          stop_ = m->data;
        });
    geometry_msgs::TransformStamped tf = tf2::eigenToTransform(spec_.opticalPose());
    tf.header.frame_id = "world";
    tf.child_frame_id = rossini_ros::topics::cameraFrame("cam_nw");
    tf_broadcaster_.sendTransform(tf);
    spinner_.start();
    // Wait (wall time) until the node is connected.
    for (int i = 0; i < 300 && (cloud_pub_.getNumSubscribers() == 0 || sep_sub_.getNumPublishers() == 0); ++i) {
      tick(0.01);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_GT(cloud_pub_.getNumSubscribers(), 0u) << "separation_monitor does not subscribe to the cloud";
  }

  void onSeparation(const rossini_msgs::Separation::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    received_.push_back({now_, *m});
  }

  /// Advances sim time by dt and gives the node (wall) time to react.
  void tick(double dt) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      now_ += dt;
    }
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(now_);
    clock_pub_.publish(c);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }

  sensor_msgs::PointCloud2Ptr render() {
    auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();
    cloud->header.stamp = ros::Time(now_);
    cloud->header.frame_id = rossini_ros::topics::cameraFrame("cam_nw");
    sensor_msgs::PointCloud2Modifier mod(*cloud);
    mod.setPointCloud2FieldsByString(1, "xyz");
    mod.resize(static_cast<std::size_t>(camera_->width() * camera_->height()));
    cloud->width = static_cast<std::uint32_t>(camera_->width());
    cloud->height = static_cast<std::uint32_t>(camera_->height());
    cloud->row_step = cloud->width * cloud->point_step;
    camera_->render(cloud->data.data(), cloud->point_step);
    return cloud;
  }

  /// One camera frame (1/24 s): joint state + the given cloud (or none).
  void frame(const std::function<void(sensor_msgs::PointCloud2&)>& modify = {}, bool publish_cloud = true) {
    tick(1.0 / 24.0);
    joints_.header.stamp = ros::Time(now_);
    joint_pub_.publish(joints_);
    if (publish_cloud) {
      auto cloud = render();
      if (modify) modify(*cloud);
      cloud_pub_.publish(cloud);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }

  /// Waits (up to `frames` frames) for a Separation received after `since` [sim s] satisfying pred.
  std::optional<std::pair<double, rossini_msgs::Separation>> waitFor(
      const std::function<bool(const rossini_msgs::Separation&)>& pred, int frames,
      const std::function<void(sensor_msgs::PointCloud2&)>& modify = {}, bool publish_cloud = true) {
    const double since = now_;
    for (int f = 0; f < frames; ++f) {
      frame(modify, publish_cloud);
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [t, m] : received_)
        if (t > since && pred(m)) return std::make_pair(t, m);
    }
    return std::nullopt;
  }

  std::string lastReason() {
    std::lock_guard<std::mutex> lock(mutex_);
    return received_.empty() ? "(nothing received)" : received_.back().second.reason;
  }

  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_{2};
  rossini_core::CellDescription cell_;
  rossini_core::CameraSpec spec_;
  std::vector<rossini_core::Capsule> robot_caps_;
  std::optional<rossini_sim::DepthCameraSimulator> camera_;
  sensor_msgs::JointState joints_;
  ros::Publisher clock_pub_, joint_pub_, cloud_pub_;
  ros::Subscriber sep_sub_, stop_sub_;
  tf2_ros::StaticTransformBroadcaster tf_broadcaster_;
  std::mutex mutex_;
  inline static double now_ = 1.0;  ///< [s] sim time, kept across the tests of the node (it never goes back)
  std::vector<std::pair<double, rossini_msgs::Separation>> received_;
  std::optional<bool> stop_;
};

const auto kValid = [](const rossini_msgs::Separation& m) { return m.valid && !m.stop; };

TEST_F(Rs4Inputs, FailSafeRulesAndRecovery) {
  // Background (background_frames = 3 in rs4_inputs.test), then valid without a human.
  auto ok = waitFor(kValid, 60);
  ASSERT_TRUE(ok) << lastReason();
  EXPECT_EQ(ok->second.human_voxels, 0u);
  EXPECT_GT(ok->second.robot_voxels, 0u);
  EXPECT_EQ(ok->second.header.frame_id, "world");

  // Unknown frame.
  auto bad = waitFor(
      [](const rossini_msgs::Separation& m) {
        return !m.valid && m.stop && m.reason.find("no_such_frame") != std::string::npos;
      },
      20, [](sensor_msgs::PointCloud2& c) { c.header.frame_id = "no_such_frame"; });
  ASSERT_TRUE(bad) << lastReason();
  EXPECT_NE(bad->second.reason.find("camera cam_nw"), std::string::npos) << bad->second.reason;
  EXPECT_EQ(bad->second.delta_s, 0.0);
  ASSERT_TRUE(waitFor(kValid, 20)) << "no recovery after the unknown frame: " << lastReason();

  // Wrong fields: no z.
  bad = waitFor(
      [](const rossini_msgs::Separation& m) {
        return !m.valid && m.stop && m.reason.find("no field 'z'") != std::string::npos;
      },
      20, [](sensor_msgs::PointCloud2& c) { c.fields.pop_back(); });
  ASSERT_TRUE(bad) << lastReason();
  EXPECT_NE(bad->second.reason.find("camera cam_nw"), std::string::npos) << bad->second.reason;
  EXPECT_NE(bad->second.reason.find("cam_nw_optical_frame"), std::string::npos) << bad->second.reason;
  ASSERT_TRUE(waitFor(kValid, 20)) << "no recovery after the cloud without z: " << lastReason();

  // Empty cloud.
  bad = waitFor(
      [](const rossini_msgs::Separation& m) {
        return !m.valid && m.stop && m.reason.find("empty") != std::string::npos;
      },
      20,
      [](sensor_msgs::PointCloud2& c) {
        c.width = 0;
        c.height = 0;
        c.data.clear();
      });
  ASSERT_TRUE(bad) << lastReason();
  ASSERT_TRUE(waitFor(kValid, 20)) << "no recovery after the empty cloud: " << lastReason();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ASSERT_TRUE(stop_.has_value());
    EXPECT_FALSE(*stop_);
  }

  // The camera's clouds arrive late: each is stamped 0.2 s before it comes, more than max_cloud_age (the watchdog
  // plus one frame period, 0.125 s): refused as delayed although they keep coming; valid again when on time.
  bad = waitFor(
      [](const rossini_msgs::Separation& m) {
        return !m.valid && m.stop && m.reason.find("delayed") != std::string::npos;
      },
      10, [](sensor_msgs::PointCloud2& c) { c.header.stamp -= ros::Duration(0.2); });
  ASSERT_TRUE(bad) << lastReason();
  EXPECT_NE(bad->second.reason.find("camera cam_nw"), std::string::npos) << bad->second.reason;
  EXPECT_NE(bad->second.reason.find("max_cloud_age"), std::string::npos) << bad->second.reason;
  ASSERT_TRUE(waitFor(kValid, 20)) << "no recovery after the delayed clouds: " << lastReason();

  // The camera freezes: its driver re-stamps one cloud. The third identical cloud in a row (frozen_frames 3 in
  // rs4.yaml), two frame periods after the first, is refused; a cloud with new data is fused again.
  {
    const std::vector<std::uint8_t> still = render()->data;
    const double first_frozen = now_ + 1.0 / 24.0;
    bad = waitFor(
        [](const rossini_msgs::Separation& m) {
          return !m.valid && m.stop && m.reason.find("frozen") != std::string::npos;
        },
        10, [&still](sensor_msgs::PointCloud2& c) { c.data = still; });
    ASSERT_TRUE(bad) << lastReason();
    EXPECT_NE(bad->second.reason.find("camera cam_nw"), std::string::npos) << bad->second.reason;
    EXPECT_LE(bad->first - first_frozen, 2.0 / 24.0 + 1e-6) << bad->second.reason;
    ASSERT_TRUE(waitFor(kValid, 20)) << "no recovery after the frozen camera: " << lastReason();
  }

  // The camera falls silent: stop within the watchdog time (2 frame periods = 0.0833 s) plus one watchdog
  // check period (watchdog / 4) and one clock step of this test (1/24 s).
  const double last_cloud = now_;
  bad = waitFor(
      [](const rossini_msgs::Separation& m) {
        return !m.valid && m.stop && m.reason.find("silent") != std::string::npos;
      },
      20, {}, false);
  ASSERT_TRUE(bad) << lastReason();
  EXPECT_NE(bad->second.reason.find("camera cam_nw"), std::string::npos) << bad->second.reason;
  EXPECT_LE(bad->first - last_cloud, 2.0 / 24.0 + 2.0 / 24.0 / 4.0 + 1.0 / 24.0 + 1e-6);
  std::lock_guard<std::mutex> lock(mutex_);
  ASSERT_TRUE(stop_.has_value());
  EXPECT_TRUE(*stop_);
}

// octomap_server's services on RS4's voxel map. The Separation messages are matched by the frame they answer.
TEST_F(Rs4Inputs, ResetAndClearTheBackground) {
  ASSERT_TRUE(waitFor(kValid, 60)) << lastReason();
  EXPECT_STREQ(ros::service_traits::md5sum<rossini_msgs::BoundingBoxQuery>(), "93aa3d73b866f04880927745f4aab303")
      << "octomap_msgs/BoundingBoxQuery's MD5 sum";
  ASSERT_TRUE(ros::service::waitForService("/rs4/reset", ros::Duration(10.0)));
  ASSERT_TRUE(ros::service::waitForService("/rs4/clear_bbx", ros::Duration(10.0)));
  const auto learning = [](const rossini_msgs::Separation& m) {
    return !m.valid && m.stop && m.reason.find("background") != std::string::npos;
  };
  // reset: stop until background_frames (3, rs4_inputs.test) frames are learned again, then valid.
  const auto reset_and_learn = [&]() -> std::optional<double> {
    std_srvs::Empty reset;
    if (!ros::service::call("/rs4/reset", reset)) return std::nullopt;
    const double called = now_;
    if (!waitFor(learning, 5)) return std::nullopt;
    const auto ok = waitFor(kValid, 30);
    if (!ok) return std::nullopt;
    return ok->first - called;
  };
  const auto relearned = reset_and_learn();
  ASSERT_TRUE(relearned) << lastReason();
  EXPECT_GE(*relearned, 3.0 / 24.0 - 1e-6) << "valid before 3 frames were learned";

  // A crate in front of the bench while the background is learned: hidden in the background.
  std::vector<rossini_core::Capsule> with_crate = robot_caps_;
  with_crate.push_back({rossini_core::Vec3(0.0, -0.9, 0.5), rossini_core::Vec3(0.0, -0.9, 1.1), 0.12});
  camera_->setCapsules(with_crate);
  ASSERT_TRUE(reset_and_learn()) << lastReason();
  const auto hidden = waitFor(kValid, 5);
  ASSERT_TRUE(hidden) << lastReason();
  EXPECT_EQ(hidden->second.human_voxels, 0u) << "the premise: the crate was learned as background";

  rossini_msgs::BoundingBoxQuery bbx;
  bbx.request.min.x = 0.4;  // min > max on x: refused
  bbx.request.max.x = -0.4;
  EXPECT_FALSE(ros::service::call("/rs4/clear_bbx", bbx));
  bbx.request.min.x = -0.4;
  bbx.request.min.y = -1.3;
  bbx.request.min.z = 0.2;
  bbx.request.max.x = 0.4;
  bbx.request.max.y = -0.5;
  bbx.request.max.z = 1.5;
  ASSERT_TRUE(ros::service::call("/rs4/clear_bbx", bbx));
  const auto seen = waitFor([](const rossini_msgs::Separation& m) { return m.valid && m.human_voxels > 0; }, 5);
  ASSERT_TRUE(seen) << "the crate in the cleared box is not seen: " << lastReason();

  // The crate taken away, the cell learned again: nothing human.
  camera_->setCapsules(robot_caps_);
  ASSERT_TRUE(reset_and_learn()) << lastReason();
  const auto empty = waitFor(kValid, 5);
  ASSERT_TRUE(empty) << lastReason();
  EXPECT_EQ(empty->second.human_voxels, 0u);
}

// rs4/octomap_binary: octomap_msgs/Octomap on the wire (its MD5 sum), a binary OcTree at the monitor's resolution in
// the cell frame, whose occupied voxels are the ones the Separation of the same frame counted, an object in front of
// the bench among them.
TEST_F(Rs4Inputs, TheVoxelMapIsPublishedAsAnOctomap) {
  EXPECT_STREQ(ros::message_traits::md5sum<rossini_msgs::Octomap>(), "9a45536b45c5e409cd49f04bb2d9999f")
      << "octomap_msgs/Octomap's MD5 sum";
  std::mutex map_mutex;
  std::optional<rossini_msgs::Octomap> map;
  const ros::Subscriber sub = nh_.subscribe<rossini_msgs::Octomap>(rossini_ros::topics::kOctomapBinary, 1,
                                                                   [&](const rossini_msgs::Octomap::ConstPtr& m) {
                                                                     std::lock_guard<std::mutex> lock(map_mutex);
                                                                     map = *m;
                                                                   });
  ASSERT_TRUE(waitFor(kValid, 60)) << lastReason();
  // An object in front of the bench, not in the learned background.
  const rossini_core::Vec3 a(0.0, -0.9, 0.5), b(0.0, -0.9, 1.1);
  std::vector<rossini_core::Capsule> with_object = robot_caps_;
  with_object.push_back({a, b, 0.12});
  camera_->setCapsules(with_object);
  bool got = false;
  for (int f = 0; f < 100 && !got; ++f) {
    frame();
    std::lock_guard<std::mutex> lock(map_mutex);
    got = map && map->header.stamp.toSec() > now_ - 0.5;  // a map of a frame with the object
  }
  camera_->setCapsules(robot_caps_);
  ASSERT_TRUE(got) << "no map on " << sub.getTopic() << " within 100 frames";
  rossini_msgs::Octomap m;
  {
    std::lock_guard<std::mutex> lock(map_mutex);
    m = *map;
  }
  double resolution = 0.0;
  ASSERT_TRUE(ros::param::get("/rs4/resolution", resolution));
  EXPECT_TRUE(m.binary);
  EXPECT_EQ(m.id, "OcTree");
  EXPECT_DOUBLE_EQ(m.resolution, resolution);
  EXPECT_EQ(m.header.frame_id, cell_.frame);
  octomap::OcTree tree(m.resolution);
  std::stringstream in(std::string(m.data.begin(), m.data.end()), std::ios::in | std::ios::binary);
  tree.readBinaryData(in);
  std::size_t occupied = 0, near_object = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    occupied += static_cast<std::size_t>(std::pow(8, 16 - it.getDepth()));
    const octomap::point3d c = it.getCoordinate();
    const rossini_core::Vec3 p(c.x(), c.y(), c.z());
    if (rossini_core::capsuleDistance({p, p, 0.0}, {a, b, 0.12}).distance < 2 * resolution) ++near_object;
  }
  EXPECT_GT(near_object, 0u) << "the object's voxels are not in the map";
  std::optional<rossini_msgs::Separation> same;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [t, s] : received_)
      if (s.header.stamp == m.header.stamp) same = s;
  }
  ASSERT_TRUE(same) << "no Separation stamped like the map";
  EXPECT_EQ(occupied, same->occupied_voxels);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_rs4_inputs");
  return RUN_ALL_TESTS();
}
