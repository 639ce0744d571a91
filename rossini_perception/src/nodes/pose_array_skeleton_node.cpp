/// pose_array_skeleton: a tracker's geometry_msgs/PoseArray on ~poses (one pose per human-model joint, in the
/// order of ~joint_names; orientations ignored) → rossini_msgs/HumanSkeleton on topics::kHumanSkeleton, with
/// finite-difference velocities (SkeletonAdapter). A sample in another frame than ~frame (the cell's, `world`) or
/// malformed is not published, and the error names the fault: the safety shells then go stale and the robot holds.
#include "skeleton_msg.h"

#include "rossini_perception/skeleton_adapter.h"

#include <geometry_msgs/PoseArray.h>
#include <ros/ros.h>
#include <rossini_core/description.h>
#include <rossini_msgs/HumanSkeleton.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/params.h>
#include <rossini_ros/topics.h>

#include <memory>
#include <string>
#include <vector>

namespace rossini_perception {

class PoseArraySkeletonNode {
 public:
  PoseArraySkeletonNode(ros::NodeHandle nh, ros::NodeHandle pnh) {
    adapter_ = adapterFromParams(pnh);
    frame_ = rossini_ros::optionalParam<std::string>(pnh, "frame", "world");
    pub_ = nh.advertise<rossini_msgs::HumanSkeleton>(rossini_ros::topics::kHumanSkeleton, 10);
    sub_ = pnh.subscribe("poses", 10, &PoseArraySkeletonNode::onPoses, this, ros::TransportHints().tcpNoDelay());
    ROS_INFO("pose_array_skeleton: %zu joints from %s in frame %s to %s", adapter_->names().size(),
             sub_.getTopic().c_str(), frame_.c_str(), pub_.getTopic().c_str());
  }

 private:
  void onPoses(const geometry_msgs::PoseArray::ConstPtr& msg) {
    if (msg->header.frame_id != frame_) {
      ROS_ERROR_THROTTLE(1.0, "pose_array_skeleton: poses in frame '%s', expected '%s': not published",
                         msg->header.frame_id.c_str(), frame_.c_str());
      return;
    }
    std::vector<rossini_core::Vec3> positions;
    for (const auto& p : msg->poses) positions.emplace_back(p.position.x, p.position.y, p.position.z);
    const SkeletonAdapter::Sample s = adapter_->convert(msg->header.stamp.toSec(), positions);
    if (!s.ok) {
      ROS_ERROR_THROTTLE(1.0, "pose_array_skeleton: %s: not published", s.error.c_str());
      return;
    }
    pub_.publish(skeletonMsg(s, msg->header.stamp, msg->header.frame_id));
  }

  std::string frame_;
  std::unique_ptr<SkeletonAdapter> adapter_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace rossini_perception

int main(int argc, char** argv) {
  return rossini_ros::spinNode<rossini_perception::PoseArraySkeletonNode>(argc, argv, "pose_array_skeleton");
}
