/// tf_skeleton: a motion-capture system that publishes its rigid bodies or markers as TF frames (as OptiTrack's and
/// Vicon's ROS drivers do) → rossini_msgs/HumanSkeleton on topics::kHumanSkeleton, in ~frame (the cell's, `world`).
/// ~frames[i] is the TF frame whose origin is the human-model joint ~joint_names[i]; each is transformed into ~frame
/// with tf2 (the mocap's own frame may be anywhere in the TF tree). At ~rate the latest transforms are read; a sample
/// is published when they are newer than the last one (its stamp: the oldest of them), with finite-difference
/// velocities (SkeletonAdapter). A frame that TF cannot transform, or transforms older than ~max_age, publish nothing,
/// and the error names the frame: the safety shells then go stale and the robot holds.
#include "skeleton_msg.h"

#include "rossini_perception/skeleton_adapter.h"

#include <ros/ros.h>
#include <rossini_core/description.h>
#include <rossini_ros/node_main.h>
#include <rossini_ros/params.h>
#include <rossini_ros/topics.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace rossini_perception {

class TfSkeletonNode {
 public:
  TfSkeletonNode(ros::NodeHandle nh, ros::NodeHandle pnh) : listener_(buffer_, nh) {
    adapter_ = adapterFromParams(pnh);
    const std::vector<std::string>& names = adapter_->names();
    frames_ = rossini_ros::requiredParam<std::vector<std::string>>(pnh, "frames");
    if (frames_.size() != names.size())
      throw std::runtime_error("parameter " + pnh.resolveName("frames") + " has " + std::to_string(frames_.size()) +
                               " frames for " + std::to_string(names.size()) + " joints in " +
                               pnh.resolveName("joint_names"));
    frame_ = rossini_ros::optionalParam<std::string>(pnh, "frame", "world");
    const double rate = rossini_ros::optionalParam(pnh, "rate", 100.0);
    max_age_ = rossini_ros::optionalParam(pnh, "max_age", 0.1);
    if (!(rate > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("rate") + " must be > 0 Hz");
    if (!(max_age_ > 0.0)) throw std::runtime_error("parameter " + pnh.resolveName("max_age") + " must be > 0 s");
    pub_ = nh.advertise<rossini_msgs::HumanSkeleton>(rossini_ros::topics::kHumanSkeleton, 10);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), &TfSkeletonNode::onTimer, this);
    ROS_INFO("tf_skeleton: %zu joints from TF frames (%s, ...) in %s at %.0f Hz to %s", names.size(),
             frames_.front().c_str(), frame_.c_str(), rate, pub_.getTopic().c_str());
  }

 private:
  void onTimer(const ros::TimerEvent&) {
    std::vector<rossini_core::Vec3> positions;
    double oldest = std::numeric_limits<double>::infinity();
    for (const std::string& f : frames_) {
      geometry_msgs::TransformStamped t;
      try {
        t = buffer_.lookupTransform(frame_, f, ros::Time(0));
      } catch (const tf2::TransformException& e) {
        ROS_ERROR_THROTTLE(1.0, "tf_skeleton: frame '%s' in '%s': %s: not published", f.c_str(), frame_.c_str(),
                           e.what());
        return;
      }
      positions.emplace_back(t.transform.translation.x, t.transform.translation.y, t.transform.translation.z);
      oldest = std::min(oldest, t.header.stamp.toSec());
    }
    const double age = ros::Time::now().toSec() - oldest;
    if (age > max_age_) {
      ROS_ERROR_THROTTLE(1.0, "tf_skeleton: the oldest of the frames is %.3f s old (max_age %.3f s): not published",
                         age, max_age_);
      return;
    }
    if (oldest <= last_stamp_) return;  // nothing new since the last sample (the tracker is slower than ~rate)
    const SkeletonAdapter::Sample s = adapter_->convert(oldest, positions);
    if (!s.ok) {
      ROS_ERROR_THROTTLE(1.0, "tf_skeleton: %s: not published", s.error.c_str());
      return;
    }
    last_stamp_ = oldest;
    pub_.publish(skeletonMsg(s, ros::Time(oldest), frame_));
  }

  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  std::vector<std::string> frames_;
  std::string frame_;
  double max_age_ = 0.1;
  double last_stamp_ = -std::numeric_limits<double>::infinity();
  std::unique_ptr<SkeletonAdapter> adapter_;
  ros::Publisher pub_;
  ros::Timer timer_;
};

}  // namespace rossini_perception

int main(int argc, char** argv) {
  return rossini_ros::spinNode<rossini_perception::TfSkeletonNode>(argc, argv, "tf_skeleton");
}
