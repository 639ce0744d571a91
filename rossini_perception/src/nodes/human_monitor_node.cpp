/// human_monitor: work areas occupied by the human (isHA_i of eq. 4.2) and task progress by open-end DTW
/// (section 2.7), published as rossini_msgs/HumanState (parameters and topics in README.md).
#include "rossini_perception/human_monitor.h"
#include "rossini_perception/ros_conversions.h"

#include <ros/ros.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_msgs/HumanState.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

#include <boost/make_shared.hpp>

#include <memory>

namespace rossini_perception {
namespace topics = rossini_ros::topics;

class HumanMonitorNode {
 public:
  HumanMonitorNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    const std::string cell_file = requiredParam<std::string>(pnh, "cell_file");
    const std::string description_dir = packagePathParam(pnh, "description_dir", "rossini_description", "");
    const std::string refs = packagePathParam(pnh, "references_dir", "rossini_perception", "/data/references/lab");
    AreaMonitor::Params ap;
    ap.points = optionalParam(pnh, "area_points", ap.points);
    ap.exit_hysteresis = optionalParam(pnh, "exit_hysteresis", ap.exit_hysteresis);
    timeout_ = optionalParam(pnh, "skeleton_timeout", 0.2);
    const double rate = optionalParam(pnh, "rate", 50.0);
    if (!(timeout_ > 0 && rate > 0)) throw std::runtime_error("skeleton_timeout and rate must be > 0");
    const auto cell = rossini_core::loadCell(cell_file, description_dir);
    frame_ = cell.frame;
    areas_ = std::make_unique<AreaMonitor>(cell.areas, ap);
    auto references = loadTaskReferences(refs);
    for (const auto& [id, r] : references)
      if (std::none_of(cell.areas.begin(), cell.areas.end(), [&](const auto& a) { return a.id == r.area; }))
        throw std::runtime_error(refs + ": task " + id + ": area " + r.area + " is not an area of " + cell_file);
    ROS_INFO("human_monitor: %zu task references from %s", references.size(), refs.c_str());
    progress_ = std::make_unique<TaskProgressEstimator>(std::move(references));
    pub_ = nh_.advertise<rossini_msgs::HumanState>(topics::kHumanState, 10);
    skeleton_sub_ = nh_.subscribe(topics::kHumanSkeleton, 50, &HumanMonitorNode::onSkeleton, this,
                                  ros::TransportHints().tcpNoDelay());
    task_sub_ = nh_.subscribe(topics::kHumanTask, 10, &HumanMonitorNode::onTask, this);
    timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &HumanMonitorNode::onTimer, this);
  }

 private:
  void onTask(const std_msgs::String::ConstPtr& msg) {
    const double now = ros::Time::now().toSec();
    if (!msg->data.empty() && !progress_->hasReference(msg->data))
      ROS_WARN("human_monitor: no OE-DTW reference for task '%s': its completion stays 0", msg->data.c_str());
    progress_->setActiveTask(msg->data, now);
    ROS_INFO("human_monitor: active human task '%s'", msg->data.c_str());
  }

  void onSkeleton(const rossini_msgs::HumanSkeleton::ConstPtr& msg) {
    if (msg->positions.size() != msg->names.size()) return;
    if (msg->header.frame_id != frame_) {  // the areas are in the cell frame: a skeleton elsewhere is not compared
      ROS_ERROR_THROTTLE(5.0, "human_monitor: skeleton in frame '%s', expected the cell frame '%s'; ignored",
                         msg->header.frame_id.c_str(), frame_.c_str());
      return;
    }
    JointMap joints;
    for (std::size_t i = 0; i < msg->names.size(); ++i) {
      const auto& p = msg->positions[i];
      const Vec3 v(p.x, p.y, p.z);
      if (!v.allFinite()) return;
      joints[msg->names[i]] = v;
    }
    const auto occupied = areas_->update(joints);
    progress_->update(msg->header.stamp.toSec(), joints, occupied);
    last_stamp_ = msg->header.stamp;
  }

  void onTimer(const ros::TimerEvent&) {
    const ros::Time now = ros::Time::now();
    if (now.isZero()) return;
    auto s = boost::make_shared<rossini_msgs::HumanState>();
    s->header.frame_id = frame_;
    s->header.stamp = last_stamp_.isZero() ? now : last_stamp_;
    s->valid = !last_stamp_.isZero() && (now - last_stamp_).toSec() <= timeout_;
    // While invalid the last known areas are held (the human may still be there): consumers that ignore
    // `valid` then keep avoiding them rather than seeing an empty cell.
    s->occupied_areas = areas_->occupied();
    for (const auto& e : progress_->estimates()) {
      rossini_msgs::TaskProgress t;
      t.task_id = e.task;
      t.active = e.active;
      t.completion = e.completion;
      t.elapsed = e.elapsed;
      t.nominal_duration = e.nominal_duration;
      t.remaining_time = e.remaining_time;
      s->tasks.push_back(t);
    }
    pub_.publish(s);
  }

  ros::NodeHandle nh_;
  std::unique_ptr<AreaMonitor> areas_;
  std::unique_ptr<TaskProgressEstimator> progress_;
  double timeout_ = 0.2;
  std::string frame_;  ///< the cell frame
  ros::Time last_stamp_;
  ros::Publisher pub_;
  ros::Subscriber skeleton_sub_, task_sub_;
  ros::Timer timer_;
};

}  // namespace rossini_perception

int main(int argc, char** argv) {
  return rossini_ros::spinNode<rossini_perception::HumanMonitorNode>(argc, argv, "human_monitor");
}
