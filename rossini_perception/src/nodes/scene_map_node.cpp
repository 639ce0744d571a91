/// scene_map: the semantic scene map of section 4.2.2. Keeps the cell's objects with pose and status,
/// compares them with the simulator's object observations (topics::kSimObjects), publishes
/// rossini_msgs/SceneObjects on topics::kSceneObjects (latched; on every change and at ~rate) and a
/// std_msgs/String on ~events per status change (also logged with ROS_WARN).
#include "rossini_perception/ros_conversions.h"
#include "rossini_perception/scene_map.h"

#include <ros/ros.h>
#include <rossini_msgs/SceneObjects.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/topics.h>
#include <std_msgs/String.h>

#include <boost/make_shared.hpp>

#include <memory>

namespace rossini_perception {
namespace topics = rossini_ros::topics;

class SceneMapNode {
 public:
  SceneMapNode(ros::NodeHandle nh, ros::NodeHandle pnh) {
    const std::string cell_file = requiredParam<std::string>(pnh, "cell_file");
    const std::string description_dir = packagePathParam(pnh, "description_dir", "rossini_description", "");
    SceneMap::Params p;
    p.position_tolerance = optionalParam(pnh, "position_tolerance", p.position_tolerance);
    p.angle_tolerance = optionalParam(pnh, "angle_tolerance", p.angle_tolerance);
    const double rate = optionalParam(pnh, "rate", 1.0);
    if (!(rate > 0)) throw std::runtime_error("rate must be > 0");
    const auto cell = rossini_core::loadCell(cell_file, description_dir);
    frame_ = cell.frame;
    map_ = std::make_unique<SceneMap>(cell, p);
    pub_ = nh.advertise<rossini_msgs::SceneObjects>(topics::kSceneObjects, 1, true);
    event_pub_ = pnh.advertise<std_msgs::String>("events", 20);
    sub_ = nh.subscribe(topics::kSimObjects, 5, &SceneMapNode::onObjects, this);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), [this](const ros::TimerEvent&) { publish(); });
    publish();
  }

 private:
  void onObjects(const rossini_msgs::SceneObjects::ConstPtr& msg) {
    std::vector<ObjectObservation> obs;
    for (const auto& o : msg->objects) {
      ObjectObservation ob;
      ob.id = o.id;
      const Eigen::Quaterniond q(o.pose.orientation.w, o.pose.orientation.x, o.pose.orientation.y,
                                 o.pose.orientation.z);
      ob.pose = Eigen::Isometry3d::Identity();
      ob.pose.translation() = Vec3(o.pose.position.x, o.pose.position.y, o.pose.position.z);
      ob.pose.linear() = q.norm() > 1e-9 ? q.normalized().toRotationMatrix() : Eigen::Matrix3d::Identity();
      ob.damaged = o.status == rossini_msgs::SceneObject::STATUS_DAMAGED;
      obs.push_back(ob);
    }
    std::vector<std::string> unknown;
    const auto events = map_->observe(obs, &unknown);
    for (const auto& id : unknown) ROS_WARN_THROTTLE(10.0, "scene_map: object '%s' is not in the cell", id.c_str());
    for (const auto& e : events) {
      ROS_WARN("scene_map: %s", e.description.c_str());
      std_msgs::String s;
      s.data = e.description;
      event_pub_.publish(s);
    }
    stamp_ = msg->header.stamp;
    if (!events.empty()) publish();
  }

  void publish() {
    auto out = boost::make_shared<rossini_msgs::SceneObjects>();
    out->header.stamp = stamp_.isZero() ? ros::Time::now() : stamp_;
    out->header.frame_id = frame_;
    for (const auto& o : map_->objects()) {
      rossini_msgs::SceneObject m;
      m.id = o.id;
      m.type = o.type;
      m.area = o.area;
      m.size.x = o.size.x();
      m.size.y = o.size.y();
      m.size.z = o.size.z();
      const Eigen::Quaterniond q(o.pose.linear());
      m.pose.position.x = o.pose.translation().x();
      m.pose.position.y = o.pose.translation().y();
      m.pose.position.z = o.pose.translation().z();
      m.pose.orientation.x = q.x();
      m.pose.orientation.y = q.y();
      m.pose.orientation.z = q.z();
      m.pose.orientation.w = q.w();
      m.status = static_cast<std::uint8_t>(o.status);
      out->objects.push_back(m);
    }
    pub_.publish(out);
  }

  std::unique_ptr<SceneMap> map_;
  ros::Time stamp_;
  std::string frame_;  ///< the cell frame
  ros::Publisher pub_, event_pub_;
  ros::Subscriber sub_;
  ros::Timer timer_;
};

}  // namespace rossini_perception

int main(int argc, char** argv) {
  return rossini_ros::spinNode<rossini_perception::SceneMapNode>(argc, argv, "scene_map");
}
