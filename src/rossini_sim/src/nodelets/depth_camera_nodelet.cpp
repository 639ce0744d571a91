/// rossini_sim/DepthCameraNodelet: one simulated depth camera of the cell file (parameter ~camera).
/// Renders, at the camera rate and only while someone subscribes, an organized sensor_msgs/PointCloud2
/// (x, y, z float32) in topics::cameraFrame(camera) on topics::cameraPoints(camera), from the static
/// cell geometry, the robots' link capsules at their latest joint state (topics::kJointStates) and the
/// ground-truth human capsules (topics::kGroundTruthHuman; the camera is simulated hardware).
/// Publishes the static TF world -> <camera>_optical_frame.
#include "rossini_sim/depth_camera_simulator.h"
#include "rossini_sim/injected_faults.h"
#include "rossini_sim/ros_params.h"

#include <rossini_core/description.h>
#include <rossini_msgs/CapsuleArray.h>
#include <rossini_msgs/SimFault.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/topics.h>

#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rossini_sim {

namespace {

/// All camera nodelets of a manager share one static broadcaster: separate broadcasters in one
/// process share the latched /tf_static publication, so each would hide the others' frames.
void sendStaticTransform(const geometry_msgs::TransformStamped& transform) {
  static std::mutex mutex;
  static std::unique_ptr<tf2_ros::StaticTransformBroadcaster> broadcaster;
  std::lock_guard<std::mutex> lock(mutex);
  if (!broadcaster) broadcaster = std::make_unique<tf2_ros::StaticTransformBroadcaster>();
  broadcaster->sendTransform(transform);
}

}  // namespace

class DepthCameraNodelet : public nodelet::Nodelet {
 public:
  struct Params {
    std::string cell_file;         ///< required: cells/<cell>.yaml
    std::string description_dir;   ///< rossini_description directory
    std::string camera;            ///< required: camera name in the cell
    int width = 0, height = 0;     ///< [px] <= 0: the cell's
    double rate = 0.0;             ///< [Hz] <= 0: the cell's
    double min_range = -1.0;       ///< [m] < 0: the cell's
    double max_range = -1.0;       ///< [m] < 0: the cell's
    double noise_stddev = 0.0;     ///< [m] constant depth noise standard deviation
    double noise_quadratic = 0.0;  ///< [1/m] depth noise standard deviation growing with depth^2
    int seed = 1;                  ///< noise seed
  };

 private:
  struct Robot {
    rossini_core::RobotInstance instance;
    rossini_core::KinematicChain chain;
    Eigen::Isometry3d world_from_root;
    Eigen::VectorXd q;
    bool received = false;
  };

  void onInit() override {
    try {
      initialize();
    } catch (const std::exception& e) {
      // The manager says only "Failed to load nodelet": the cause goes to the log first.
      NODELET_FATAL("depth camera: %s", e.what());
      throw;
    }
  }

  void initialize() {
    ros::NodeHandle& nh = getNodeHandle();
    const ros::NodeHandle& pnh = getPrivateNodeHandle();
    params_ = readParameters(pnh);
    const rossini_core::CellDescription cell = rossini_core::loadCell(params_.cell_file, params_.description_dir);
    const rossini_core::CameraSpec* spec = nullptr;
    for (const auto& c : cell.cameras)
      if (c.name == params_.camera) spec = &c;
    if (!spec)
      throw std::runtime_error("parameter " + pnh.resolveName("camera") + ": no camera '" + params_.camera + "' in " +
                               params_.cell_file);
    DepthCameraConfig config = DepthCameraConfig::fromSpec(*spec);
    if (params_.width > 0) config.width = params_.width;
    if (params_.height > 0) config.height = params_.height;
    if (params_.min_range >= 0.0) config.min_range = params_.min_range;
    if (params_.max_range >= 0.0) config.max_range = params_.max_range;
    config.noise_stddev = params_.noise_stddev;
    config.noise_quadratic = params_.noise_quadratic;
    config.seed = static_cast<std::uint32_t>(params_.seed);
    sim_.emplace(config, cell.static_geometry);
    frame_ = rossini_ros::topics::cameraFrame(params_.camera);

    for (const auto& r : cell.robots) {
      const rossini_core::RobotModel model = rossini_core::loadRobotModel(params_.description_dir, r.model);
      robots_.push_back({r, model.chain(), r.base_pose.isometry(), r.home, false});
    }

    geometry_msgs::TransformStamped optical = tf2::eigenToTransform(config.optical_pose);
    optical.header.frame_id = cell.frame;
    optical.header.stamp = ros::Time::now();
    optical.child_frame_id = frame_;
    sendStaticTransform(optical);

    const double rate = params_.rate > 0.0 ? params_.rate : spec->rate;
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>(rossini_ros::topics::cameraPoints(params_.camera), 2);
    joint_sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 20, &DepthCameraNodelet::onJointState, this);
    human_sub_ = nh.subscribe(rossini_ros::topics::kGroundTruthHuman, 2, &DepthCameraNodelet::onHuman, this);
    fault_sub_ = nh.subscribe(rossini_ros::topics::kSimFaults, 10, &DepthCameraNodelet::onFault, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), &DepthCameraNodelet::onTimer, this);
    NODELET_INFO("depth camera %s: %dx%d at %.1f Hz, range [%.2f, %.2f] m, %zu static primitives, %zu robots",
                 params_.camera.c_str(), config.width, config.height, rate, config.min_range, config.max_range,
                 cell.static_geometry.size(), robots_.size());
  }

  static Params readParameters(const ros::NodeHandle& pnh) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.camera = requiredParam<std::string>(pnh, "camera");
    p.description_dir = descriptionDirParam(pnh);
    p.width = optionalParam(pnh, "width", p.width);
    p.height = optionalParam(pnh, "height", p.height);
    p.rate = optionalParam(pnh, "rate", p.rate);
    p.min_range = optionalParam(pnh, "min_range", p.min_range);
    p.max_range = optionalParam(pnh, "max_range", p.max_range);
    p.noise_stddev = optionalParam(pnh, "noise_stddev", p.noise_stddev);
    p.noise_quadratic = optionalParam(pnh, "noise_quadratic", p.noise_quadratic);
    p.seed = optionalParam(pnh, "seed", p.seed);
    return p;
  }

  /// rossini_ros::readJoints' rule; a malformed joint state leaves the robot drawn where it was.
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (Robot& robot : robots_) {
      const rossini_ros::JointReading joints = rossini_ros::readJoints(*msg, robot.chain.jointNames());
      if (!joints.ok()) continue;
      robot.q = joints.q;
      robot.received = true;
    }
  }

  void onHuman(const rossini_msgs::CapsuleArray::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    human_ = msg;
  }

  /// A fault for this camera: FREEZE repeats the last cloud with new stamps, SILENCE publishes nothing, DELAY
  /// publishes each cloud `delay` s after it was taken (stamped when taken), UNKNOWN_FRAME labels the clouds with a
  /// frame that no transform leads to (a camera whose TF is missing).
  void onFault(const rossini_msgs::SimFault::ConstPtr& f) {
    using rossini_msgs::SimFault;
    if (f->target != params_.camera) return;
    static const std::map<std::uint8_t, std::string> kPlayed = {{SimFault::FREEZE, "frozen"},
                                                                {SimFault::SILENCE, "silent"},
                                                                {SimFault::DELAY, "delayed"},
                                                                {SimFault::UNKNOWN_FRAME, "in an unknown frame"}};
    const auto played = kPlayed.find(f->kind);
    if (played == kPlayed.end()) {
      NODELET_WARN("depth camera %s: fault kind %d is not one a camera plays (FREEZE, SILENCE, DELAY, UNKNOWN_FRAME)",
                   params_.camera.c_str(), f->kind);
      return;
    }
    if (f->kind == SimFault::DELAY && !(f->delay > 0.0 && f->delay < 60.0)) {
      NODELET_WARN("depth camera %s: a DELAY fault needs a delay in (0, 60) s, got %g s", params_.camera.c_str(),
                   f->delay);
      return;
    }
    const double start = f->header.stamp.isZero() ? ros::Time::now().toSec() : f->header.stamp.toSec();
    std::lock_guard<std::mutex> lock(mutex_);
    faults_.inject(f->kind, start, f->duration);
    if (f->kind == SimFault::DELAY) delay_ = f->delay;
    NODELET_WARN("depth camera %s: injected fault: %s for %.2f s", params_.camera.c_str(), played->second.c_str(),
                 f->duration);
  }

  void onTimer(const ros::TimerEvent&) {
    if (cloud_pub_.getNumSubscribers() == 0) return;  // lazy: render only for a subscriber
    const ros::Time now = ros::Time::now();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (faults_.active(rossini_msgs::SimFault::SILENCE, now.toSec())) return;
      delaying_ = faults_.active(rossini_msgs::SimFault::DELAY, now.toSec());
      if (!delaying_) delayed_.clear();  // what was still in transit when the delay ended is lost
      if (faults_.active(rossini_msgs::SimFault::FREEZE, now.toSec()) && last_cloud_) {
        auto frozen = boost::make_shared<sensor_msgs::PointCloud2>(*last_cloud_);
        frozen->header.stamp = now;
        cloud_pub_.publish(frozen);
        return;
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      sim_->clearCapsules();
      for (const Robot& robot : robots_) {
        if (!robot.received) continue;
        for (const rossini_core::Capsule& c : robot.chain.capsules(robot.q))
          sim_->addCapsule({robot.world_from_root * c.a, robot.world_from_root * c.b, c.radius});
      }
      if (human_ && human_->valid)
        for (const auto& c : human_->capsules) sim_->addCapsule(rossini_ros::fromMsg(c));
    }
    auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();
    cloud->header.stamp = now;
    cloud->header.frame_id = frame_;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (faults_.active(rossini_msgs::SimFault::UNKNOWN_FRAME, now.toSec())) cloud->header.frame_id += "_uncalibrated";
    }
    sensor_msgs::PointCloud2Modifier modifier(*cloud);
    modifier.setPointCloud2Fields(3, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                  "z", 1, sensor_msgs::PointField::FLOAT32);
    modifier.resize(static_cast<std::size_t>(sim_->width()) * static_cast<std::size_t>(sim_->height()));
    cloud->height = static_cast<std::uint32_t>(sim_->height());
    cloud->width = static_cast<std::uint32_t>(sim_->width());
    cloud->row_step = cloud->width * cloud->point_step;
    cloud->is_dense = false;
    sim_->render(cloud->data.data(), cloud->point_step);
    std::lock_guard<std::mutex> lock(mutex_);
    last_cloud_ = cloud;
    if (!delaying_) {
      cloud_pub_.publish(cloud);
      return;
    }
    delayed_.push_back(cloud);
    while (!delayed_.empty() && (now - delayed_.front()->header.stamp).toSec() >= delay_ - 1e-9) {
      cloud_pub_.publish(delayed_.front());
      delayed_.pop_front();
    }
  }

  Params params_;
  std::optional<DepthCameraSimulator> sim_;
  std::string frame_;
  std::vector<Robot> robots_;
  rossini_msgs::CapsuleArray::ConstPtr human_;
  InjectedFaults faults_;
  sensor_msgs::PointCloud2::ConstPtr last_cloud_;           ///< what a frozen camera repeats
  std::deque<sensor_msgs::PointCloud2::ConstPtr> delayed_;  ///< clouds taken but not yet delivered (DELAY)
  double delay_ = 0.0;                                      ///< [s] of the DELAY fault
  bool delaying_ = false;
  std::mutex mutex_;
  ros::Publisher cloud_pub_;
  ros::Subscriber joint_sub_, human_sub_, fault_sub_;
  ros::Timer timer_;
};

}  // namespace rossini_sim

PLUGINLIB_EXPORT_CLASS(rossini_sim::DepthCameraNodelet, nodelet::Nodelet)
