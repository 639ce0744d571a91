/// rostest (load_failures.test): a nodelet whose onInit fails names the cause in the log, where the nodelet manager
/// itself says only that the load failed. The test loads RS4 and the simulated depth camera into a manager with a
/// camera the cell does not have, a cell file that does not exist, a retired safety parameter, a cell without
/// safety values and a URDF of the cell's own that is not the robot's, and waits for the FATAL line on /rosout.
#include <nodelet/NodeletLoad.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>

#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace {

class LoadFailures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    nh_ = std::make_unique<ros::NodeHandle>();
    sub_ = nh_->subscribe<rosgraph_msgs::Log>(
        "/rosout", 100,
        boost::function<void(const rosgraph_msgs::Log::ConstPtr&)>([](const rosgraph_msgs::Log::ConstPtr& m) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (m->level >= rosgraph_msgs::Log::ERROR) errors_.push_back(m->msg);
        }));
    spinner_ = std::make_unique<ros::AsyncSpinner>(1);
    spinner_->start();
    ASSERT_TRUE(ros::service::waitForService("/manager/load_nodelet", ros::Duration(30.0)));
    // This node's own /rosout publisher and the manager's: the manager's lines reach the test.
    for (int i = 0; i < 200 && sub_.getNumPublishers() < 2; ++i) ros::WallDuration(0.05).sleep();
    ASSERT_GE(sub_.getNumPublishers(), 2u) << "the manager's /rosout does not connect";
  }
  static void TearDownTestSuite() {
    sub_.shutdown();
    spinner_.reset();
    nh_.reset();
  }

  /// Loads `type` as `name`: whether the manager loaded it (a failed load fails the service call).
  static bool load(const std::string& name, const std::string& type) {
    nodelet::NodeletLoad srv;
    srv.request.name = name;
    srv.request.type = type;
    return ros::service::call("/manager/load_nodelet", srv) && srv.response.success;
  }

  /// Waits (wall time) for an ERROR or FATAL line on /rosout that holds every one of `parts`.
  static bool logged(const std::vector<std::string>& parts, double timeout = 10.0) {
    const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::WallTime::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (const std::string& line : errors_) {
          bool all = true;
          for (const std::string& p : parts) all = all && line.find(p) != std::string::npos;
          if (all) return true;
        }
      }
      ros::WallDuration(0.05).sleep();
    }
    return false;
  }

  static std::string errors() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string all;
    for (const std::string& e : errors_) all += "\n  " + e;
    return all.empty() ? " (none)" : all;
  }

  static inline std::unique_ptr<ros::NodeHandle> nh_;
  static inline std::unique_ptr<ros::AsyncSpinner> spinner_;
  static inline ros::Subscriber sub_;
  static inline std::mutex mutex_;
  static inline std::vector<std::string> errors_;
};

TEST_F(LoadFailures, Rs4NamesTheUnknownCamera) {
  EXPECT_FALSE(load("/rs4_unknown_camera", "rossini_rs4/SeparationMonitorNodelet"));
  EXPECT_TRUE(logged({"rs4", "/rs4_unknown_camera/cameras", "no camera 'cam_nope'"})) << "errors:" << errors();
}

TEST_F(LoadFailures, Rs4NamesTheMissingCellFile) {
  EXPECT_FALSE(load("/rs4_missing_cell", "rossini_rs4/SeparationMonitorNodelet"));
  EXPECT_TRUE(logged({"rs4", "/nonexistent/rossini/cell.yaml"})) << "errors:" << errors();
}

// The ISO/TS 15066 values are the cell file's: an ssm_preset of an older launch is refused, not ignored, and a cell
// without them is refused, naming the file.
TEST_F(LoadFailures, Rs4RefusesARetiredSafetyParameter) {
  EXPECT_FALSE(load("/rs4_retired_preset", "rossini_rs4/SeparationMonitorNodelet"));
  EXPECT_TRUE(logged({"rs4", "/rs4_retired_preset/ssm_preset is no longer read", "'safety' section", "lab.yaml"}))
      << "errors:" << errors();
}

TEST_F(LoadFailures, Rs4RefusesACellWithoutSafetyValues) {
  EXPECT_FALSE(load("/rs4_no_safety", "rossini_rs4/SeparationMonitorNodelet"));
  EXPECT_TRUE(logged({"rs4", "sim_test_cell.yaml", "no 'safety' section", "RS4 needs"})) << "errors:" << errors();
}

// ~robot_description names the cell's own URDF: one whose chain is not the model's, or a parameter that holds none,
// is refused naming the parameter (rossini_ros::robotModelFor).
TEST_F(LoadFailures, Rs4RefusesAUrdfThatIsNotTheRobots) {
  EXPECT_FALSE(load("/rs4_wrong_urdf", "rossini_rs4/SeparationMonitorNodelet"));
  EXPECT_TRUE(
      logged({"rs4", "/rs4_wrong_urdf/robot_description", "/prbt_urdf", "prbt_joint_1", "robot model ur10e has"}))
      << "errors:" << errors();
  EXPECT_FALSE(load("/rs4_missing_urdf", "rossini_rs4/SeparationMonitorNodelet"));
  EXPECT_TRUE(logged({"rs4", "/rs4_missing_urdf/robot_description", "/no_such_urdf", "holds no URDF"}))
      << "errors:" << errors();
}

TEST_F(LoadFailures, TheDepthCameraNamesTheUnknownCamera) {
  EXPECT_FALSE(load("/camera_unknown", "rossini_sim/DepthCameraNodelet"));
  EXPECT_TRUE(logged({"depth camera", "/camera_unknown/camera", "no camera 'cam_nope'"})) << "errors:" << errors();
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_load_failures");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
