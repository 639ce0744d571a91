#include "rossini_snapshot/snapshot_renderer.h"

#include <ros/package.h>
#include <rossini_core/description.h>
#include <rossini_ros/topics.h>
#include <rviz/config.h>
#include <rviz/display.h>
#include <rviz/render_panel.h>
#include <rviz/view_controller.h>
#include <rviz/view_manager.h>
#include <rviz/visualization_manager.h>
#include <rviz/yaml_config_reader.h>

#include <OgrePixelFormat.h>
#include <OgreRenderWindow.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QImage>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;
namespace topics = rossini_ros::topics;

namespace rossini_snapshot {
namespace {

constexpr int kMaxSide = 8192;           ///< [px] largest accepted width or height
constexpr double kResizeTimeout = 5.0;   ///< [s] wall time for the render window to take a new size
constexpr double kUpdateTimeout = 2.0;   ///< [s] wall time for the displays' update cycles before a grab
constexpr double kServiceMargin = 30.0;  ///< [s] added to wait_timeout for a service call's answer

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

void checkSide(const std::string& name, int value) {
  if (value <= 0 || value > kMaxSide)
    throw std::runtime_error("~" + name + ": must be in [1, " + std::to_string(kMaxSide) + "] px (got " +
                             std::to_string(value) + ")");
}

std::string shutdownMessage(const std::string& path) {
  return "snapshot of '" + path + "' not taken: the renderer is shutting down";
}

}  // namespace

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  auto optional = [&pnh](const std::string& name, auto& value, const char* expected) {
    if (pnh.hasParam(name) && !pnh.getParam(name, value))
      throw std::runtime_error("~" + name + " (" + pnh.resolveName(name) + "): must be " + expected);
  };
  p.config = ros::package::getPath("rossini_snapshot") + "/config/default.rviz";
  optional("config", p.config, "a string (path of an .rviz file)");
  if (!fs::is_regular_file(p.config)) throw std::runtime_error("~config: '" + p.config + "' is not a readable file");
  optional("width", p.width, "an integer [px]");
  optional("height", p.height, "an integer [px]");
  checkSide("width", p.width);
  checkSide("height", p.height);
  optional("times", p.times, "a list of numbers [s]");
  for (double t : p.times)
    if (!std::isfinite(t) || t < 0.0)
      throw std::runtime_error("~times: every time must be a finite number >= 0 s (got " + std::to_string(t) + ")");
  std::sort(p.times.begin(), p.times.end());
  optional("output_dir", p.output_dir, "a string (directory)");
  if (!p.times.empty() && p.output_dir.empty())
    throw std::runtime_error("~output_dir: required when ~times is set (where snapshot_<t>.png files go)");
  optional("view", p.view, "a string (name of a saved view of ~config)");
  optional("overlay", p.overlay, "a boolean");
  optional("render_on_demand", p.render_on_demand, "a boolean");
  optional("cameras", p.cameras, "a list of camera names");
  optional("cell", p.cell, "a string (path of a cell file)");
  if (!p.cell.empty()) {
    try {
      const auto cell = rossini_core::loadCell(p.cell, ros::package::getPath("rossini_description"));
      for (const auto& camera : cell.cameras)
        if (std::find(p.cameras.begin(), p.cameras.end(), camera.name) == p.cameras.end())
          p.cameras.push_back(camera.name);
    } catch (const std::exception& e) {
      throw std::runtime_error("~cell: " + std::string(e.what()));
    }
  }
  optional("wait_for_frames", p.wait_for_frames, "a list of TF frame names");
  optional("wait_timeout", p.wait_timeout, "a number [s]");
  if (!std::isfinite(p.wait_timeout) || p.wait_timeout < 0.0)
    throw std::runtime_error("~wait_timeout: must be a finite number >= 0 s");
  optional("exit_after_times", p.exit_after_times, "a boolean");
  if (p.exit_after_times && p.times.empty())
    throw std::runtime_error("~exit_after_times: needs ~times (the renderer would never exit)");
  return p;
}

std::string timedSnapshotName(double t) {
  std::ostringstream name;
  name << "snapshot_" << t << ".png";
  return name.str();
}

SnapshotRenderer::SnapshotRenderer(const Params& params, ros::NodeHandle nh)
    : params_(params), nh_(std::move(nh)), pending_times_(params.times) {
  tf_buffer_ = std::make_shared<tf2_ros::Buffer>();
  tf_listener_ = std::make_shared<tf2_ros::TransformListener>(*tf_buffer_);

  panel_ = new rviz::RenderPanel();
  manager_ = new rviz::VisualizationManager(panel_, nullptr, tf_buffer_, tf_listener_);
  panel_->initialize(manager_->getSceneManager(), manager_);
  manager_->initialize();
  try {
    loadConfig();
    addCameraDisplays();
  } catch (...) {
    delete manager_;
    delete panel_;
    throw;
  }
  connect(manager_, &rviz::VisualizationManager::preUpdate, this, &SnapshotRenderer::onPreUpdate);
  panel_->resize(params_.width, params_.height);
  panel_->show();
  if (!params_.render_on_demand) manager_->startUpdate();

  nh_.setCallbackQueue(&queue_);
  service_ = nh_.advertiseService(topics::kSnapshotService, &SnapshotRenderer::onSnapshot, this);
  subscribers_.push_back(nh_.subscribe(topics::kScalingState, 10, &SnapshotRenderer::onScalingState, this));
  subscribers_.push_back(nh_.subscribe(topics::kSeparation, 10, &SnapshotRenderer::onSeparation, this));
  subscribers_.push_back(nh_.subscribe(topics::kCbfState, 1, &SnapshotRenderer::onCbfState, this));
  subscribers_.push_back(nh_.subscribe(topics::kHumanTask, 10, &SnapshotRenderer::onHumanTask, this));
  subscribers_.push_back(nh_.subscribe(topics::kTaskEvents, 100, &SnapshotRenderer::onTaskEvent, this));
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();

  connect(&tick_, &QTimer::timeout, this, &SnapshotRenderer::onTick);
  tick_.start(20);
  ROS_INFO_STREAM("snapshot_renderer: loaded '"
                  << params_.config << "', serving " << topics::kSnapshotService
                  << (params_.times.empty() ? "" : ", timed snapshots into " + params_.output_dir));
}

SnapshotRenderer::~SnapshotRenderer() {
  tick_.stop();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    shutting_down_ = true;
    for (auto& request : requests_) request.result->set_value({false, shutdownMessage(request.path)});
    requests_.clear();
  }
  spinner_->stop();  // returns once the service callbacks above have their answers
  service_.shutdown();
  subscribers_.clear();
  delete manager_;
  delete panel_;
}

void SnapshotRenderer::loadConfig() {
  rviz::YamlConfigReader reader;
  rviz::Config config;
  reader.readFile(config, QString::fromStdString(params_.config));
  if (reader.error())
    throw std::runtime_error("~config: cannot read '" + params_.config + "': " + reader.errorMessage().toStdString());
  const rviz::Config visualization = config.mapGetChild("Visualization Manager");
  if (!visualization.isValid())
    throw std::runtime_error("~config: '" + params_.config + "' has no 'Visualization Manager' section");
  manager_->load(visualization);
  if (params_.view.empty()) return;
  rviz::ViewManager* views = manager_->getViewManager();
  std::vector<std::string> names;
  for (int i = 0; i < views->getNumViews(); ++i) {
    names.push_back(views->getViewAt(i)->getNameStd());
    if (names.back() == params_.view) {
      views->setCurrentFrom(views->getViewAt(i));
      return;
    }
  }
  throw std::runtime_error("~view: no view named '" + params_.view + "' in '" + params_.config +
                           "' (saved views: " + (names.empty() ? std::string("none") : join(names)) + ")");
}

void SnapshotRenderer::addCameraDisplays() {
  for (const auto& camera : params_.cameras) {
    rviz::Display* display =
        manager_->createDisplay("rviz/PointCloud2", QString::fromStdString("cloud " + camera), true);
    display->subProp("Topic")->setValue(QString::fromStdString(topics::cameraPoints(camera)));
    display->subProp("Style")->setValue("Points");
    display->subProp("Size (Pixels)")->setValue(2);
  }
}

bool SnapshotRenderer::onSnapshot(rossini_msgs::Snapshot::Request& req, rossini_msgs::Snapshot::Response& res) {
  if (req.width > static_cast<uint32_t>(kMaxSide) || req.height > static_cast<uint32_t>(kMaxSide)) {
    res.success = false;
    res.message = "snapshot of '" + req.path + "' refused: width and height must be at most " +
                  std::to_string(kMaxSide) + " px (got " + std::to_string(req.width) + "x" +
                  std::to_string(req.height) + ")";
    return true;
  }
  Request request{req.path, static_cast<int>(req.width), static_cast<int>(req.height), req.view,
                  std::make_shared<std::promise<RenderResult>>()};
  std::future<RenderResult> future = request.result->get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (shutting_down_) {
      res.success = false;
      res.message = shutdownMessage(req.path);
      return true;
    }
    requests_.push_back(request);
  }
  const double timeout = params_.wait_timeout + kServiceMargin;
  if (future.wait_for(std::chrono::duration<double>(timeout)) != std::future_status::ready) {
    res.success = false;
    res.message = "snapshot of '" + req.path + "' not answered within " + std::to_string(timeout) + " s";
    return true;
  }
  const RenderResult result = future.get();
  res.success = result.success;
  res.message = result.message;
  return true;
}

void SnapshotRenderer::onScalingState(const rossini_msgs::ScalingState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  overlay_.alpha = msg->alpha;
}

void SnapshotRenderer::onSeparation(const rossini_msgs::Separation::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  overlay_.d_min = msg->min_distance;
  overlay_.separation_valid = msg->valid;
  overlay_.stop = msg->stop;
}

void SnapshotRenderer::onCbfState(const rossini_msgs::CbfState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  overlay_.cbf = CbfOverlay{msg->enabled != 0, msg->mode, msg->radius, msg->follow_distance, msg->min_safety_h};
}

void SnapshotRenderer::onHumanTask(const std_msgs::String::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  overlay_.human_task = msg->data;
}

void SnapshotRenderer::onTaskEvent(const rossini_msgs::TaskEvent::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (msg->event == rossini_msgs::TaskEvent::JOB_FINISHED) {
    overlay_.robot_tasks.clear();
    return;
  }
  if (msg->agent != rossini_msgs::TaskEvent::AGENT_ROBOT) return;
  switch (msg->event) {
    case rossini_msgs::TaskEvent::STARTED: overlay_.robot_tasks.insert(msg->task_id); break;
    case rossini_msgs::TaskEvent::SUCCEEDED:
    case rossini_msgs::TaskEvent::FAILED:
    case rossini_msgs::TaskEvent::REASSIGNED: overlay_.robot_tasks.erase(msg->task_id); break;
    default: break;  // REFUSED concerns a human command, not the robot's task
  }
}

void SnapshotRenderer::onPreUpdate() { ++update_count_; }

void SnapshotRenderer::onTick() {
  if (busy_) return;  // a render is processing events below; it will come back here when done
  busy_ = true;
  const ros::Time now = ros::Time::now();
  while (!pending_times_.empty() && ros::Time::isValid() && !now.isZero() && now.toSec() >= pending_times_.front()) {
    const double t = pending_times_.front();
    pending_times_.erase(pending_times_.begin());
    const RenderResult result =
        render({(fs::path(params_.output_dir) / timedSnapshotName(t)).string(), 0, 0, "", nullptr});
    if (result.success)
      ROS_INFO_STREAM("snapshot_renderer: t = " << t << " s: " << result.message);
    else
      ROS_ERROR_STREAM("snapshot_renderer: t = " << t << " s: " << result.message);
    if (pending_times_.empty() && params_.exit_after_times) Q_EMIT finished();
  }
  while (true) {
    Request request;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (requests_.empty()) break;
      request = requests_.front();
      requests_.pop_front();
    }
    request.result->set_value(render(request));
  }
  busy_ = false;
}

template <class Condition>
bool SnapshotRenderer::processEventsUntil(Condition done, double timeout_s) {
  QElapsedTimer clock;
  clock.start();
  while (!done()) {
    if (clock.elapsed() > static_cast<qint64>(timeout_s * 1000.0)) return done();
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  return true;
}

std::vector<std::string> SnapshotRenderer::missingFrames() const {
  std::vector<std::string> missing;
  const std::string fixed = manager_->getFixedFrame().toStdString();
  for (const auto& frame : params_.wait_for_frames)
    if (!tf_buffer_->canTransform(fixed, frame, ros::Time(0))) missing.push_back(frame);
  return missing;
}

RenderResult SnapshotRenderer::render(const Request& request) {
  const int width = request.width > 0 ? request.width : params_.width;
  const int height = request.height > 0 ? request.height : params_.height;
  const fs::path path(request.path);
  const std::string name = "'" + request.path + "'";
  if (request.path.empty()) return {false, "snapshot refused: the path is empty"};
  if (path.extension() != ".png") return {false, "snapshot " + name + " refused: the file name must end in .png"};
  if (path.has_parent_path()) {
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error)
      return {false, "snapshot " + name + " refused: cannot create directory '" + path.parent_path().string() +
                         "': " + error.message()};
  }

  if (params_.render_on_demand) manager_->startUpdate();
  struct StopUpdate {
    rviz::VisualizationManager* manager;
    bool on_demand;
    ~StopUpdate() {
      if (on_demand) manager->stopUpdate();
    }
  } stop_update{manager_, params_.render_on_demand};

  rviz::ViewManager* views = manager_->getViewManager();
  std::unique_ptr<rviz::ViewController> previous_view;
  if (!request.view.empty()) {
    rviz::ViewController* named = nullptr;
    std::vector<std::string> names;
    for (int i = 0; i < views->getNumViews(); ++i) {
      names.push_back(views->getViewAt(i)->getNameStd());
      if (names.back() == request.view) named = views->getViewAt(i);
    }
    if (!named)
      return {false, "snapshot " + name + " refused: no view named '" + request.view + "' in '" + params_.config +
                         "' (saved views: " + (names.empty() ? std::string("none") : join(names)) + ")"};
    previous_view.reset(views->copy(views->getCurrent()));
    views->setCurrentFrom(named);
  }

  Ogre::RenderWindow* window = panel_->getRenderWindow();
  panel_->resize(width, height);
  const bool resized = processEventsUntil(
      [&] { return static_cast<int>(window->getWidth()) == width && static_cast<int>(window->getHeight()) == height; },
      kResizeTimeout);
  RenderResult result;
  if (!resized) {
    result = {false, "snapshot " + name + " failed: the render window did not take the size " + std::to_string(width) +
                         "x" + std::to_string(height) + " px (is the X screen large enough?)"};
  } else {
    processEventsUntil([this] { return missingFrames().empty(); }, params_.wait_timeout);
    const std::vector<std::string> missing = missingFrames();
    // Two update cycles after the frames resolved (three when updating on demand: the first one drains the
    // queued messages): the displays have placed everything they know.
    const unsigned long start = update_count_;
    processEventsUntil([&] { return update_count_ >= start + (params_.render_on_demand ? 3 : 2); }, kUpdateTimeout);

    window->update(false);
    QImage image(width, height, QImage::Format_RGB32);
    window->copyContentsToMemory(Ogre::Box(0, 0, width, height),
                                 Ogre::PixelBox(width, height, 1, Ogre::PF_X8R8G8B8, image.bits()),
                                 Ogre::RenderTarget::FB_BACK);
    window->swapBuffers();

    if (params_.overlay) {
      OverlayState state;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        state = overlay_;
      }
      state.sim_time = ros::Time::now().toSec();
      drawOverlay(image, overlayLines(state));
    }
    if (!image.save(QString::fromStdString(request.path), "PNG")) {
      result = {false, "snapshot " + name + " failed: cannot write the file"};
    } else {
      result = {true, "wrote " + name + " (" + std::to_string(width) + "x" + std::to_string(height) + " px)"};
      if (!missing.empty())
        result.message +=
            "; frames not available after " + std::to_string(params_.wait_timeout) + " s: " + join(missing);
    }
  }
  if (previous_view) views->setCurrentFrom(previous_view.get());
  return result;
}

}  // namespace rossini_snapshot
