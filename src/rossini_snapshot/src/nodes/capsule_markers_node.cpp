/// @file capsule_markers_node.cpp
/// capsule_markers: shows rossini_msgs/CapsuleArray in rviz. Subscribes to topics::kHumanShells (the
/// perception layer's dynamic safety shells) and republishes each array as a
/// visualization_msgs/MarkerArray on kHumanCapsuleMarkers (remap either to show another capsule source).
#include <ros/ros.h>
#include <rossini_ros/capsules.h>
#include <rossini_ros/topics.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "capsule_markers");
  ros::NodeHandle nh;
  ros::Publisher publisher =
      nh.advertise<visualization_msgs::MarkerArray>(rossini_ros::topics::kHumanCapsuleMarkers, 1);
  ros::Subscriber subscriber = nh.subscribe<rossini_msgs::CapsuleArray>(
      rossini_ros::topics::kHumanShells, 1, [&publisher](const rossini_msgs::CapsuleArray::ConstPtr& msg) {
        publisher.publish(rossini_ros::capsuleMarkers(*msg, "human"));
      });
  ros::spin();
  return 0;
}
