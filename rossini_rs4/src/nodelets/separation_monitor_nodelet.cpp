/// rossini_rs4/SeparationMonitorNodelet: the ROS wrapper of rossini_rs4::SeparationMonitor (README.md has the
/// parameters, topics and fail-safe rules). Clouds of every camera are transformed to `world` with tf2 and handed
/// to a CloudSetAssembler; when it completes a frame (one cloud per camera, chosen by stamp) the map is rebuilt and
/// rossini_msgs/Separation published. A timer
/// publishes the fail-safe state (valid = false, stop = true) while a camera is silent longer than the
/// watchdog time, a cloud was rejected, or no joint state has arrived.
#include "rossini_rs4/cloud_set_assembler.h"
#include "rossini_rs4/separation_monitor.h"

#include <rossini_core/description.h>
#include <rossini_msgs/BoundingBoxQuery.h>
#include <rossini_msgs/Octomap.h>
#include <rossini_msgs/Separation.h>
#include <rossini_ros/joint_state.h>
#include <rossini_ros/params.h>
#include <rossini_ros/point_cloud.h>
#include <rossini_ros/robot_bases.h>
#include <rossini_ros/robot_model.h>
#include <rossini_ros/topics.h>

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/PointCloud2.h>
#include <sensor_msgs/point_cloud2_iterator.h>
#include <std_msgs/Bool.h>
#include <std_srvs/Empty.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>
#include <pluginlib/class_list_macros.hpp>

#include <boost/make_shared.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rossini_rs4 {

namespace {

using rossini_ros::CloudError;
using rossini_ros::optionalParam;
using rossini_ros::requiredParam;
using rossini_ros::toWorldPoints;

geometry_msgs::Point toPoint(const Vec3& v) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = v.z();
  return p;
}

}  // namespace

class SeparationMonitorNodelet : public nodelet::Nodelet {
 public:
  struct Params {
    std::string cell_file;               ///< required
    std::string description_dir;         ///< default: the rossini_description package
    std::string robot;                   ///< robot instance; default: the cell's first robot
    std::vector<std::string> cameras;    ///< default: every camera of the cell
    std::vector<double> camera_periods;  ///< [s] one per camera, 1 / its rate in the cell (not a parameter)
    double watchdog_time = -1.0;         ///< [s] < 0: two frame periods of the slowest camera
    double max_cloud_age = -1.0;         ///< [s] a latest cloud taken longer ago is stale; < 0: watchdog + 1 period
    std::string background_file;         ///< kept across a restart in the same launch (/run_id); empty: none
    double octomap_rate = 1.0;           ///< [Hz] the OcTree on rs4/octomap_binary while subscribed; 0: never
    MonitorParams monitor;               ///< resolution, ranges, decay, padding, clusters, background, ...
  };

 private:
  struct Camera {
    std::string name, topic, frame;
    ros::Subscriber sub;
    bool received = false;
    double stamp = 0.0;  ///< [s] of its latest accepted cloud
    ros::Time last_receipt;
    std::string error;  ///< non-empty: the last cloud was rejected
  };

  /// Unloaded (its loader died, or the manager shuts down): no callback may run on while the members it uses are
  /// destroyed (the mutex is declared last, so it goes first).
  ~SeparationMonitorNodelet() override {
    timer_.stop();
    joint_sub_.shutdown();
    reset_srv_.shutdown();
    clear_bbx_srv_.shutdown();
    for (Camera& c : cameras_) c.sub.shutdown();
  }

  void onInit() override {
    try {
      initialize();
    } catch (const std::exception& e) {
      // The manager says only "Failed to load nodelet": the cause goes to the log first.
      NODELET_FATAL("rs4: %s", e.what());
      throw;
    }
  }

  void initialize() {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    rossini_core::CellDescription cell =
        rossini_core::loadCell(requiredParam<std::string>(pnh, "cell_file"), descriptionDir(pnh));
    for (const auto& line : rossini_ros::applyRobotBasesFromTf(cell, pnh, descriptionDir(pnh)))
      NODELET_INFO("rs4: %s", line.c_str());
    params_ = readParameters(pnh, cell);
    frame_ = cell.frame;
    const rossini_core::RobotInstance& instance = cell.robot(params_.robot);
    std::string said;
    const rossini_core::RobotModel model =
        rossini_ros::robotModelFor(pnh, params_.description_dir, instance.model, true, &said);
    NODELET_INFO("rs4: %s", said.c_str());
    params_.monitor.ssm = rossini_core::ssmForBase(params_.monitor.ssm, model);  // as the execution layer's rows
    chain_.emplace(model.chain());
    world_from_root_ = instance.base_pose.isometry();
    q_ = instance.home;
    monitor_ = std::make_unique<SeparationMonitor>(params_.monitor);
    assembler_.emplace(params_.camera_periods);
    run_id_ = nh.param<std::string>("/run_id", "");
    restoreBackground();

    tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    separation_pub_ = nh.advertise<rossini_msgs::Separation>(rossini_ros::topics::kSeparation, 10);
    stop_pub_ = nh.advertise<std_msgs::Bool>(rossini_ros::topics::kSafeStop, 1, true);
    voxels_pub_ = nh.advertise<sensor_msgs::PointCloud2>(rossini_ros::topics::kLabelledVoxels, 2);
    human_pub_ = nh.advertise<sensor_msgs::PointCloud2>(rossini_ros::topics::kHumanVoxels, 2);
    markers_pub_ = nh.advertise<visualization_msgs::MarkerArray>(rossini_ros::topics::kVoxelMarkers, 2);
    octomap_pub_ = nh.advertise<rossini_msgs::Octomap>(rossini_ros::topics::kOctomapBinary, 1);
    publishStop(true);

    cameras_.resize(params_.cameras.size());
    for (std::size_t i = 0; i < params_.cameras.size(); ++i) {
      Camera& c = cameras_[i];
      c.name = params_.cameras[i];
      c.topic = rossini_ros::topics::cameraPoints(c.name);
      c.frame = rossini_ros::topics::cameraFrame(c.name);
      c.sub = nh.subscribe<sensor_msgs::PointCloud2>(
          c.topic, 2,
          boost::function<void(const sensor_msgs::PointCloud2::ConstPtr&)>(
              [this, i](const sensor_msgs::PointCloud2::ConstPtr& msg) { onCloud(i, msg); }));
    }
    joint_sub_ = nh.subscribe(rossini_ros::topics::kJointStates, 20, &SeparationMonitorNodelet::onJointState, this);
    reset_srv_ = pnh.advertiseService("reset", &SeparationMonitorNodelet::onReset, this);
    clear_bbx_srv_ = pnh.advertiseService("clear_bbx", &SeparationMonitorNodelet::onClearBbx, this);

    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("rs4");
    updater_->add("separation monitor", this, &SeparationMonitorNodelet::diagnose);
    start_ = ros::Time::now();
    timer_ = nh.createTimer(ros::Duration(std::max(0.005, params_.watchdog_time / 4.0)),
                            &SeparationMonitorNodelet::onTimer, this);
    const Eigen::Vector3i g = monitor_->gridSize();
    NODELET_INFO(
        "rs4: cell %s, robot %s, %zu cameras, %.3f m voxels (%dx%dx%d), watchdog %.3f s, decay %.3f s, "
        "background from the first %d frames of the empty cell",
        cell.name.c_str(), params_.robot.c_str(), cameras_.size(), params_.monitor.resolution, g.x(), g.y(), g.z(),
        params_.watchdog_time, params_.monitor.decay_time, params_.monitor.background_frames);
  }

  /// A restarted RS4 (same launch: same /run_id) takes over the background learned at the start instead of
  /// learning the cell it sees now, with the operator in it.
  void restoreBackground() {
    if (params_.background_file.empty()) return;
    try {
      const auto file = readBackgroundFile(params_.background_file);
      if (!file) return;
      if (file->first != run_id_) {
        NODELET_INFO("rs4: %s is of another launch (run_id %s): learning the background",
                     params_.background_file.c_str(), file->first.c_str());
        return;
      }
      monitor_->restoreBackground(file->second);
      background_saved_ = true;
      NODELET_WARN("rs4: restarted: took over the background learned before from %s (%d frames)",
                   params_.background_file.c_str(), file->second.frames);
    } catch (const std::exception& e) {
      NODELET_ERROR("rs4: %s: %s; learning the background again", params_.background_file.c_str(), e.what());
    }
  }

  /// ~reset (octomap_server's): forget the background and learn it again from the next background_frames updates.
  /// Until then RS4 stops the robot (valid = false, stop = true); the cell must be empty meanwhile. The background file
  /// is removed so that a restart does not take over the background this call forgot.
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    std::lock_guard<std::mutex> lock(mutex_);
    monitor_->resetBackground();
    background_saved_ = false;
    if (!params_.background_file.empty()) std::remove(params_.background_file.c_str());
    const std::string why = "background reset by " + reset_srv_.getService() + ": learning it from the next " +
                            std::to_string(params_.monitor.background_frames) + " frames (the cell must be empty)";
    NODELET_WARN("rs4: %s", why.c_str());
    publishFailSafe(why);
    return true;
  }

  /// ~clear_bbx (octomap_server's, octomap_msgs' fields): forget the learned background in a box of the cell frame.
  /// A refused box (not finite, min > max, the background still being learned) fails the call, naming why.
  bool onClearBbx(rossini_msgs::BoundingBoxQuery::Request& req, rossini_msgs::BoundingBoxQuery::Response&) {
    std::lock_guard<std::mutex> lock(mutex_);
    const Vec3 min(req.min.x, req.min.y, req.min.z), max(req.max.x, req.max.y, req.max.z);
    try {
      const std::size_t cleared = monitor_->clearBackground(min, max);
      NODELET_WARN(
          "rs4: %s: %zu voxels of the box [%.3f %.3f %.3f] - [%.3f %.3f %.3f] m in %s are no longer background",
          clear_bbx_srv_.getService().c_str(), cleared, min.x(), min.y(), min.z(), max.x(), max.y(), max.z(),
          frame_.c_str());
      background_saved_ = false;  // the file gets the cleared background: a restart keeps it
      saveBackground();
      return true;
    } catch (const std::exception& e) {
      NODELET_ERROR("rs4: %s refused: %s", clear_bbx_srv_.getService().c_str(), e.what());
      return false;
    }
  }

  void saveBackground() {
    if (background_saved_ || params_.background_file.empty() || !monitor_->backgroundReady()) return;
    background_saved_ = true;
    try {
      writeBackgroundFile(params_.background_file, monitor_->background(), run_id_);
    } catch (const std::exception& e) {
      NODELET_ERROR("rs4: %s: a restart will learn the background again", e.what());
    }
  }

  static std::string descriptionDir(const ros::NodeHandle& pnh) {
    std::string dir = optionalParam<std::string>(pnh, "description_dir", "");
    if (dir.empty()) dir = ros::package::getPath("rossini_description");
    if (dir.empty())
      throw std::runtime_error("parameter " + pnh.resolveName("description_dir") +
                               " is not set and the rossini_description package cannot be found");
    return dir;
  }

  static Params readParameters(const ros::NodeHandle& pnh, const rossini_core::CellDescription& cell) {
    Params p;
    p.cell_file = requiredParam<std::string>(pnh, "cell_file");
    p.description_dir = descriptionDir(pnh);
    if (cell.robots.empty()) throw std::runtime_error(p.cell_file + ": the cell has no robot");
    p.robot = optionalParam<std::string>(pnh, "robot", cell.robots.front().name);
    for (const auto& c : cell.cameras) p.cameras.push_back(c.name);
    p.cameras = optionalParam(pnh, "cameras", p.cameras);
    if (p.cameras.empty()) throw std::runtime_error("parameter " + pnh.resolveName("cameras") + " is empty");
    double slowest = std::numeric_limits<double>::infinity(), max_range = 0.0;
    for (const auto& name : p.cameras) {
      const auto it =
          std::find_if(cell.cameras.begin(), cell.cameras.end(), [&](const auto& c) { return c.name == name; });
      if (it == cell.cameras.end())
        throw std::runtime_error("parameter " + pnh.resolveName("cameras") + ": no camera '" + name + "' in " +
                                 p.cell_file);
      slowest = std::min(slowest, it->rate);
      p.camera_periods.push_back(1.0 / it->rate);
      max_range = std::max(max_range, it->max_range);
    }
    p.watchdog_time = optionalParam(pnh, "watchdog_time", p.watchdog_time);
    if (p.watchdog_time <= 0.0) p.watchdog_time = 2.0 / slowest;
    p.max_cloud_age = optionalParam(pnh, "max_cloud_age", p.max_cloud_age);
    if (p.max_cloud_age <= 0.0) p.max_cloud_age = p.watchdog_time + 1.0 / slowest;
    p.background_file = optionalParam(pnh, "background_file", p.background_file);
    p.octomap_rate = optionalParam(pnh, "octomap_rate", p.octomap_rate);
    if (!(p.octomap_rate >= 0.0))
      throw std::runtime_error("parameter " + pnh.resolveName("octomap_rate") + " must be >= 0 Hz");
    MonitorParams& m = p.monitor;
    m.bounds = cell.bounds;
    m.static_geometry = cell.static_geometry;
    m.max_range = max_range;
    m.resolution = optionalParam(pnh, "resolution", m.resolution);
    m.max_range = optionalParam(pnh, "max_range", m.max_range);
    m.min_range = optionalParam(pnh, "min_range", m.min_range);
    m.decay_time = optionalParam(pnh, "decay_time", m.decay_time);
    m.robot_padding = optionalParam(pnh, "robot_padding", m.robot_padding);
    m.cluster_tolerance = optionalParam(pnh, "cluster_tolerance", m.cluster_tolerance);
    m.min_cluster_size = optionalParam(pnh, "min_cluster_size", m.min_cluster_size);
    m.background_frames = optionalParam(pnh, "background_frames", m.background_frames);
    m.background_dilation = optionalParam(pnh, "background_dilation", m.background_dilation);
    m.frozen_frames = optionalParam(pnh, "frozen_frames", m.frozen_frames);
    m.contact_distance = optionalParam(pnh, "contact_distance", m.contact_distance);
    m.speed_time_constant = optionalParam(pnh, "speed_time_constant", m.speed_time_constant);
    m.reference_robot_speed = optionalParam(pnh, "reference_robot_speed", m.reference_robot_speed);
    m.octree_free_space = optionalParam(pnh, "octree_free_space", m.octree_free_space);
    rossini_ros::refuseRetiredParam(pnh, "ssm_preset", rossini_ros::safetyValuesInCell(p.cell_file));
    m.ssm = cell.requireSafety("RS4");
    try {
      m.validate();
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error("parameters of " + pnh.getNamespace() + ": " + e.what());
    }
    return p;
  }

  /// A malformed joint state is dropped: the robot's voxels stay where the last good one put them, and the
  /// execution layer, which reads the same message by the same rule (rossini_ros::readJoints), holds the robot.
  void onJointState(const sensor_msgs::JointState::ConstPtr& msg) {
    const rossini_ros::JointReading joints = rossini_ros::readJoints(*msg, chain_->jointNames());
    if (joints.status == rossini_ros::JointReading::Status::Malformed)
      NODELET_ERROR_THROTTLE(1.0, "rs4: robot %s: %s: dropped", params_.robot.c_str(), joints.error.c_str());
    if (!joints.ok()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    q_ = joints.q;
    have_joints_ = true;
    const double t = msg->header.stamp.toSec();
    if (!joint_history_.empty() && t < joint_history_.back().first) joint_history_.clear();  // a restarted clock
    joint_history_.emplace_back(t, joints.q);
    while (joint_history_.size() > 1 && t - joint_history_[1].first > kJointHistory) joint_history_.pop_front();
  }

  /// The robot's capsules (`world`) at the joint states from the last one at or before `since` [s] on, except
  /// the latest (that is the robot of the update itself): where the arm was while the clouds were taken. At most
  /// kSweptConfigurations configurations, evenly spread, the first and the last kept.
  std::vector<rossini_core::Capsule> sweptRobot(double since) const {
    std::vector<const Eigen::VectorXd*> configs;
    std::size_t first = 0;
    for (std::size_t i = 0; i < joint_history_.size(); ++i)
      if (joint_history_[i].first <= since) first = i;
    for (std::size_t i = first; i + 1 < joint_history_.size(); ++i) configs.push_back(&joint_history_[i].second);
    std::vector<rossini_core::Capsule> swept;
    const std::size_t n = configs.size();
    const std::size_t keep = std::min(n, kSweptConfigurations);
    for (std::size_t k = 0; k < keep; ++k) {
      const std::size_t i = keep == 1 ? 0 : k * (n - 1) / (keep - 1);
      for (const auto& cap : chain_->capsules(*configs[i]))
        swept.push_back({world_from_root_ * cap.a, world_from_root_ * cap.b, cap.radius});
    }
    return swept;
  }

  void onCloud(std::size_t i, const sensor_msgs::PointCloud2::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    Camera& c = cameras_[i];
    c.last_receipt = ros::Time::now();
    c.received = true;
    std::optional<std::vector<CameraCloud>> frame;
    try {
      if (msg->header.frame_id.empty())
        throw CloudError("camera " + c.name + ": cloud on " + c.topic + " has no frame_id");
      Eigen::Isometry3d world_from_cloud;
      try {
        world_from_cloud =
            tf2::transformToEigen(tf_buffer_->lookupTransform(frame_, msg->header.frame_id, msg->header.stamp));
      } catch (const tf2::TransformException& e) {
        throw CloudError("camera " + c.name + ": no transform " + frame_ + " <- '" + msg->header.frame_id +
                         "': " + e.what());
      }
      CameraCloud cloud;
      cloud.camera = c.name;
      cloud.points = toWorldPoints(*msg, world_from_cloud, c.name);
      cloud.origin = world_from_cloud.translation();
      cloud.stamp = msg->header.stamp.toSec();
      c.stamp = cloud.stamp;
      if (!c.error.empty()) NODELET_INFO("rs4: camera %s recovered", c.name.c_str());
      c.error.clear();
      frame = assembler_->add(i, std::move(cloud));
    } catch (const CloudError& e) {
      assembler_->forget(i);
      if (c.error != e.what()) NODELET_ERROR("rs4: %s", e.what());
      c.error = e.what();
      publishFailSafe(failSafeReason());
      return;
    }
    if (frame) runUpdate(*frame);
  }

  /// Non-empty when the monitor must report the fail-safe state.
  std::string failSafeReason() const {
    std::string reason;
    const auto add = [&](const std::string& r) { reason += (reason.empty() ? "" : "; ") + r; };
    const ros::Time now = ros::Time::now();
    for (const Camera& c : cameras_) {
      if (!c.error.empty())
        add(c.error);
      else if (!c.received)
        add("camera " + c.name + ": no cloud on " + c.topic + " yet");
      else if ((now - c.last_receipt).toSec() > params_.watchdog_time)
        add("camera " + c.name + ": silent for " + std::to_string((now - c.last_receipt).toSec()) + " s (watchdog " +
            std::to_string(params_.watchdog_time) + " s) on " + c.topic);
      else if ((now - ros::Time(c.stamp)).toSec() > params_.max_cloud_age)
        add("camera " + c.name + ": its latest cloud was taken " + std::to_string((now - ros::Time(c.stamp)).toSec()) +
            " s ago (max_cloud_age " + std::to_string(params_.max_cloud_age) + " s): delayed on " + c.topic);
    }
    if (!have_joints_) add("no joint state of robot " + params_.robot + " on " + joint_sub_.getTopic());
    return reason;
  }

  /// `clouds`: one per camera, in camera order (a CloudSetAssembler frame).
  void runUpdate(const std::vector<CameraCloud>& clouds) {
    const std::string fail = failSafeReason();
    if (!have_joints_) {
      publishFailSafe(fail);
      return;
    }
    std::vector<rossini_core::Capsule> robot;
    for (const auto& cap : chain_->capsules(q_))
      robot.push_back({world_from_root_ * cap.a, world_from_root_ * cap.b, cap.radius});
    double oldest = std::numeric_limits<double>::infinity();
    for (const auto& c : clouds) oldest = std::min(oldest, c.stamp);
    const auto t0 = std::chrono::steady_clock::now();
    const SeparationResult& r = monitor_->update(clouds, robot, ros::Time::now().toSec(), sweptRobot(oldest));
    last_compute_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    update_times_.push_back(ros::Time::now());
    saveBackground();
    while (update_times_.size() > 1 && (update_times_.back() - update_times_.front()).toSec() > 2.0)
      update_times_.pop_front();
    last_latency_ = (ros::Time::now() - ros::Time(r.stamp)).toSec();

    auto msg = boost::make_shared<rossini_msgs::Separation>();
    msg->header.stamp = ros::Time(r.stamp);
    msg->header.frame_id = frame_;
    msg->valid = r.valid && fail.empty();
    msg->stop = r.stop || !fail.empty();
    msg->reason = fail.empty() ? r.reason : fail + (r.reason.empty() ? "" : "; " + r.reason);
    msg->min_distance = r.min_distance;
    msg->closest_human_point = toPoint(r.closest_human);
    msg->closest_robot_point = toPoint(r.closest_robot);
    msg->direction.x = r.direction.x();
    msg->direction.y = r.direction.y();
    msg->direction.z = r.direction.z();
    msg->human_speed = r.human_speed;
    const auto& link_capsules = chain_->linkCapsules();
    for (std::size_t k = 0; k < r.links.size() && k < link_capsules.size(); ++k) {
      rossini_msgs::LinkSeparation l;
      l.link = link_capsules[k].link;
      l.distance = r.links[k].distance;
      l.robot_point = toPoint(r.links[k].robot_point);
      l.human_point = toPoint(r.links[k].human_point);
      l.direction.x = r.links[k].direction.x();
      l.direction.y = r.links[k].direction.y();
      l.direction.z = r.links[k].direction.z();
      msg->links.push_back(l);
    }
    msg->max_robot_speed = msg->stop ? 0.0 : r.max_robot_speed;
    msg->delta_s = msg->stop ? 0.0 : r.delta_s;
    msg->occupied_voxels = r.occupied_voxels;
    msg->occluded_voxels = r.occluded_voxels;
    msg->human_voxels = r.human_voxels;
    msg->robot_voxels = r.robot_voxels;
    last_ = *msg;
    separation_pub_.publish(msg);
    publishStop(msg->stop);
    publishVoxels(r);
  }

  void publishFailSafe(const std::string& reason) {
    auto msg = boost::make_shared<rossini_msgs::Separation>();
    // now + 1 ns: camera frames are stamped on the clock's millisecond grid, and a frame taken at this very
    // instant is published later with the same stamp; consumers that pair a cycle with its Separation by
    // stamp (run_recorder's RS4-stop check) must be able to tell the two apart (41 collisions in one run).
    msg->header.stamp = ros::Time::now() + ros::Duration(0, 1);
    msg->header.frame_id = frame_;
    msg->valid = false;
    msg->stop = true;
    msg->reason = reason.empty() ? "fail-safe" : reason;
    msg->min_distance = 0.0;
    msg->max_robot_speed = 0.0;
    msg->delta_s = 0.0;
    last_ = *msg;
    separation_pub_.publish(msg);
    publishStop(true);
  }

  void publishStop(bool stop) {
    if (stop_state_ && *stop_state_ == stop) return;
    stop_state_ = stop;
    std_msgs::Bool b;
    b.data = stop;
    stop_pub_.publish(b);
  }

  void publishVoxels(const SeparationResult& r) {
    const bool labelled = voxels_pub_.getNumSubscribers() > 0, markers = markers_pub_.getNumSubscribers() > 0;
    const ros::Time stamp(r.stamp);
    if (labelled || markers) {
      const std::vector<LabelledVoxel> voxels = monitor_->labelledVoxels();
      if (labelled) {
        auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();
        cloud->header.stamp = stamp;
        cloud->header.frame_id = frame_;
        sensor_msgs::PointCloud2Modifier mod(*cloud);
        mod.setPointCloud2Fields(4, "x", 1, sensor_msgs::PointField::FLOAT32, "y", 1, sensor_msgs::PointField::FLOAT32,
                                 "z", 1, sensor_msgs::PointField::FLOAT32, "label", 1, sensor_msgs::PointField::UINT8);
        mod.resize(voxels.size());
        sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x");
        sensor_msgs::PointCloud2Iterator<std::uint8_t> l(*cloud, "label");
        for (const auto& v : voxels) {
          x[0] = v.centre.x();
          x[1] = v.centre.y();
          x[2] = v.centre.z();
          *l = static_cast<std::uint8_t>(v.label);
          ++x;
          ++l;
        }
        voxels_pub_.publish(cloud);
      }
      if (markers) publishMarkers(voxels, r, stamp);
    }
    if (human_pub_.getNumSubscribers() > 0) {
      const std::vector<Eigen::Vector3f> human = monitor_->humanVoxels();
      auto cloud = boost::make_shared<sensor_msgs::PointCloud2>();
      cloud->header.stamp = stamp;
      cloud->header.frame_id = frame_;
      sensor_msgs::PointCloud2Modifier mod(*cloud);
      mod.setPointCloud2FieldsByString(1, "xyz");
      mod.resize(human.size());
      sensor_msgs::PointCloud2Iterator<float> x(*cloud, "x");
      for (const auto& v : human) {
        x[0] = v.x();
        x[1] = v.y();
        x[2] = v.z();
        ++x;
      }
      human_pub_.publish(cloud);
    }
    publishOctomap(stamp);
  }

  /// The OcTree (built on request: only here) as octomap_msgs/Octomap's binary map, at most at ~octomap_rate.
  void publishOctomap(const ros::Time& stamp) {
    if (params_.octomap_rate <= 0.0 || octomap_pub_.getNumSubscribers() == 0) return;
    if (!last_octomap_.isZero() && stamp >= last_octomap_ &&
        (stamp - last_octomap_).toSec() < 1.0 / params_.octomap_rate)
      return;
    last_octomap_ = stamp;
    const octomap::OcTree& tree = monitor_->octree();
    auto msg = boost::make_shared<rossini_msgs::Octomap>();
    msg->header.stamp = stamp;
    msg->header.frame_id = frame_;
    msg->binary = true;
    msg->id = tree.getTreeType();
    msg->resolution = tree.getResolution();
    msg->data = binaryMapData(tree);
    octomap_pub_.publish(msg);
  }

  void publishMarkers(const std::vector<LabelledVoxel>& voxels, const SeparationResult& r, const ros::Time& stamp) {
    auto array = boost::make_shared<visualization_msgs::MarkerArray>();
    struct Style {
      const char* ns;
      float r, g, b, a;
    };
    const Style styles[5] = {{"free", 0.8f, 0.8f, 0.8f, 0.1f},
                             {"background", 0.55f, 0.55f, 0.55f, 0.6f},
                             {"occluded", 1.0f, 0.75f, 0.0f, 0.35f},
                             {"human", 0.9f, 0.1f, 0.1f, 0.9f},
                             {"robot", 0.1f, 0.3f, 0.95f, 0.3f}};
    for (int label = 1; label <= 4; ++label) {
      visualization_msgs::Marker m;
      m.header.stamp = stamp;
      m.header.frame_id = frame_;
      m.ns = styles[label].ns;
      m.id = label;
      m.type = visualization_msgs::Marker::CUBE_LIST;
      m.action = visualization_msgs::Marker::ADD;
      m.pose.orientation.w = 1.0;
      m.scale.x = m.scale.y = m.scale.z = params_.monitor.resolution;
      m.color.r = styles[label].r;
      m.color.g = styles[label].g;
      m.color.b = styles[label].b;
      m.color.a = styles[label].a;
      for (const auto& v : voxels)
        if (static_cast<int>(v.label) == label) {
          geometry_msgs::Point p;
          p.x = v.centre.x();
          p.y = v.centre.y();
          p.z = v.centre.z();
          m.points.push_back(p);
        }
      array->markers.push_back(m);
    }
    visualization_msgs::Marker line;
    line.header.stamp = stamp;
    line.header.frame_id = frame_;
    line.ns = "closest_points";
    line.id = 0;
    line.type = visualization_msgs::Marker::LINE_LIST;
    line.action = std::isfinite(r.min_distance) ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    line.pose.orientation.w = 1.0;
    line.scale.x = 0.025;
    line.color.r = 0.2f;
    line.color.g = 1.0f;
    line.color.b = 0.2f;
    line.color.a = 1.0f;
    if (std::isfinite(r.min_distance)) {
      line.points.push_back(toPoint(r.closest_robot));
      line.points.push_back(toPoint(r.closest_human));
    }
    array->markers.push_back(line);
    markers_pub_.publish(array);
  }

  void onTimer(const ros::TimerEvent&) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const std::string fail = failSafeReason();
      if (!fail.empty()) publishFailSafe(fail);
    }
    updater_->update();
  }

  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
    std::lock_guard<std::mutex> lock(mutex_);
    double rate = 0.0;
    if (update_times_.size() > 1)
      rate = static_cast<double>(update_times_.size() - 1) /
             std::max(1e-9, (update_times_.back() - update_times_.front()).toSec());
    if (!last_.valid)
      stat.summary(diagnostic_msgs::DiagnosticStatus::ERROR, last_.reason);
    else if (last_.stop)
      stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, last_.reason);
    else
      stat.summary(diagnostic_msgs::DiagnosticStatus::OK, "monitoring");
    stat.add("update rate [Hz]", rate);
    stat.add("latency [s]", last_latency_);
    stat.add("compute time [ms]", last_compute_ms_);
    stat.add("frames superseded (a camera late)", assembler_->superseded());
    stat.add("occupied voxels", last_.occupied_voxels);
    stat.add("occluded voxels", last_.occluded_voxels);
    stat.add("human voxels", last_.human_voxels);
    stat.add("robot voxels", last_.robot_voxels);
    stat.add("min distance [m]", last_.min_distance);
    stat.add("map memory [bytes]", monitor_->memoryUsage());
  }

  Params params_;
  std::string frame_;
  std::string run_id_;             ///< this launch's /run_id: tags the background file
  bool background_saved_ = false;  ///< written (or taken over) once the background is complete
  std::optional<rossini_core::KinematicChain> chain_;
  Eigen::Isometry3d world_from_root_ = Eigen::Isometry3d::Identity();
  Eigen::VectorXd q_;
  bool have_joints_ = false;
  static constexpr double kJointHistory = 1.0;                    ///< [s] of joint states kept for sweptRobot()
  static constexpr std::size_t kSweptConfigurations = 8;          ///< configurations of sweptRobot() at most
  std::deque<std::pair<double, Eigen::VectorXd>> joint_history_;  ///< (stamp [s], q), oldest first
  std::unique_ptr<SeparationMonitor> monitor_;
  std::optional<CloudSetAssembler> assembler_;
  std::vector<Camera> cameras_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher separation_pub_, stop_pub_, voxels_pub_, human_pub_, markers_pub_, octomap_pub_;
  ros::Time last_octomap_;  ///< stamp of the last map sent
  ros::Subscriber joint_sub_;
  ros::ServiceServer reset_srv_, clear_bbx_srv_;
  ros::Timer timer_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  std::optional<bool> stop_state_;
  rossini_msgs::Separation last_;
  std::deque<ros::Time> update_times_;
  double last_latency_ = 0.0, last_compute_ms_ = 0.0;
  ros::Time start_;
  std::mutex mutex_;
};

}  // namespace rossini_rs4

PLUGINLIB_EXPORT_CLASS(rossini_rs4::SeparationMonitorNodelet, nodelet::Nodelet)
