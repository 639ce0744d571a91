/// @file snapshot_renderer.h
/// Off-screen rviz renderer: a librviz RenderPanel + VisualizationManager loaded from an .rviz file,
/// rendered into PNG files on a rossini_msgs/Snapshot call (topics::kSnapshotService) and at given sim
/// times, with a QPainter text overlay (sim time, active tasks, alpha, d_min) drawn after the grab.
#pragma once

#include "rossini_snapshot/overlay.h"

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <ros/spinner.h>
#include <rossini_msgs/CbfState.h>
#include <rossini_msgs/ScalingState.h>
#include <rossini_msgs/Separation.h>
#include <rossini_msgs/Snapshot.h>
#include <rossini_msgs/TaskEvent.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <QObject>
#include <QTimer>

#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace rviz {
class RenderPanel;
class VisualizationManager;
}  // namespace rviz

namespace rossini_snapshot {

/// Parameters of the renderer (private namespace ~).
struct Params {
  std::string config;         ///< ~config: .rviz file (default: this package's config/default.rviz)
  int width = 640;            ///< ~width [px]: size used when a request gives 0
  int height = 480;           ///< ~height [px]
  std::vector<double> times;  ///< ~times [s]: sim times at which to write output_dir/snapshot_<t>.png
  std::string output_dir;     ///< ~output_dir: required when ~times is not empty
  std::string view;           ///< ~view: a saved view of ~config that becomes the current one (empty: the config's)
  bool overlay = true;        ///< ~overlay: draw the text overlay
  /// ~render_on_demand: run rviz's update loop only while a snapshot is taken (saves most of a core when
  /// the whole architecture shares two cores; displays then show the newest data they queued)
  bool render_on_demand = false;
  std::vector<std::string> cameras;  ///< ~cameras: camera names; one PointCloud2 display each (topics::cameraPoints)
  std::string cell;                  ///< ~cell: optional cell file; its cameras are added to ~cameras
  std::vector<std::string>
      wait_for_frames;            ///< ~wait_for_frames: TF frames that must resolve in the fixed frame before a render
  double wait_timeout = 5.0;      ///< ~wait_timeout [s, wall]: longest wait for those frames
  bool exit_after_times = false;  ///< ~exit_after_times: quit once every ~times snapshot is written
};

/// Reads ~config, ~view, ~width, ~height, ~times, ~output_dir, ~overlay, ~render_on_demand, ~cameras, ~cell,
/// ~wait_for_frames, ~wait_timeout and ~exit_after_times. Throws std::runtime_error naming the parameter on bad values.
Params readParameters(const ros::NodeHandle& pnh);

/// File name of the snapshot taken at sim time `t` [s]: "snapshot_<t>.png", with <t> printed with up
/// to 6 significant digits and no trailing zeros (1 -> "snapshot_1.png", 2.5 -> "snapshot_2.5.png").
std::string timedSnapshotName(double t);

/// Result of one render.
struct RenderResult {
  bool success = false;
  std::string message;
};

/// The renderer. Lives in the Qt main thread; ROS service and overlay callbacks run on a private
/// callback queue served by one AsyncSpinner thread and hand render requests to the main thread.
class SnapshotRenderer : public QObject {
  Q_OBJECT

 public:
  /// Builds the render panel and the visualization manager and loads params.config.
  /// Throws std::runtime_error when the configuration cannot be read.
  SnapshotRenderer(const Params& params, ros::NodeHandle nh);
  ~SnapshotRenderer() override;

 Q_SIGNALS:
  /// Emitted when every ~times snapshot has been written and ~exit_after_times is set.
  void finished();

 private Q_SLOTS:
  /// Main-thread tick: takes due timed snapshots and queued service requests, one at a time.
  void onTick();
  void onPreUpdate();

 private:
  struct Request {
    std::string path;
    int width = 0;
    int height = 0;
    std::string view;
    std::shared_ptr<std::promise<RenderResult>> result;
  };

  void loadConfig();
  void addCameraDisplays();
  bool onSnapshot(rossini_msgs::Snapshot::Request& req, rossini_msgs::Snapshot::Response& res);
  void onScalingState(const rossini_msgs::ScalingState::ConstPtr& msg);
  void onSeparation(const rossini_msgs::Separation::ConstPtr& msg);
  void onCbfState(const rossini_msgs::CbfState::ConstPtr& msg);
  void onHumanTask(const std_msgs::String::ConstPtr& msg);
  void onTaskEvent(const rossini_msgs::TaskEvent::ConstPtr& msg);

  /// Renders the scene at the request's size and view and writes the PNG (main thread only).
  RenderResult render(const Request& request);
  /// Processes Qt events until `done()` holds or `timeout_s` [wall s] passes; returns done().
  template <class Condition>
  bool processEventsUntil(Condition done, double timeout_s);
  /// Missing frames of params.wait_for_frames (those not transformable into the fixed frame).
  std::vector<std::string> missingFrames() const;

  Params params_;
  ros::NodeHandle nh_;
  ros::CallbackQueue queue_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
  ros::ServiceServer service_;
  std::vector<ros::Subscriber> subscribers_;

  std::shared_ptr<tf2_ros::Buffer> tf_buffer_;
  std::shared_ptr<tf2_ros::TransformListener> tf_listener_;
  rviz::RenderPanel* panel_ = nullptr;  ///< owned: deleted after the manager
  rviz::VisualizationManager* manager_ = nullptr;
  QTimer tick_;
  bool busy_ = false;
  unsigned long update_count_ = 0;  ///< number of manager update cycles started

  std::mutex mutex_;  ///< guards requests_, shutting_down_ and overlay_
  std::deque<Request> requests_;
  bool shutting_down_ = false;
  OverlayState overlay_;
  std::vector<double> pending_times_;  ///< sorted; main thread only
};

}  // namespace rossini_snapshot
