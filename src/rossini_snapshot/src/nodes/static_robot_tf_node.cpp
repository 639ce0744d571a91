/// @file static_robot_tf_node.cpp
/// static_robot_tf: publishes a robot at its zero configuration as static TF, without a simulator or
/// joint_state_publisher: parent_frame -> <prefix>/<root link> at the base pose, then every joint's
/// origin (the joint transform at q = 0) as <prefix>/<parent link> -> <prefix>/<child link>.
/// Parameters: robot_description (URDF, required), ~prefix (default "arm"), ~parent_frame (default
/// "world"), ~xyz [m] and ~rpy [rad] (base pose, default zero).
#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <urdf/model.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace {

/// Parameters of static_robot_tf.
struct Params {
  std::string robot_description;           ///< URDF text
  std::string prefix = "arm";              ///< ~prefix: TF prefix of the links ("" = none)
  std::string parent_frame = "world";      ///< ~parent_frame
  std::vector<double> xyz{0.0, 0.0, 0.0};  ///< ~xyz [m] root link position in parent_frame
  std::vector<double> rpy{0.0, 0.0, 0.0};  ///< ~rpy [rad] root link orientation in parent_frame
};

Params readParameters(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) {
  Params p;
  if (!nh.getParam("robot_description", p.robot_description) || p.robot_description.empty())
    throw std::runtime_error("robot_description (" + nh.resolveName("robot_description") +
                             "): required, the URDF text");
  auto optional = [&pnh](const std::string& name, auto& value, const char* expected) {
    if (pnh.hasParam(name) && !pnh.getParam(name, value))
      throw std::runtime_error("~" + name + ": must be " + expected);
  };
  optional("prefix", p.prefix, "a string");
  optional("parent_frame", p.parent_frame, "a string");
  optional("xyz", p.xyz, "a list of 3 numbers [m]");
  optional("rpy", p.rpy, "a list of 3 numbers [rad]");
  if (p.xyz.size() != 3) throw std::runtime_error("~xyz: expected 3 numbers [m]");
  if (p.rpy.size() != 3) throw std::runtime_error("~rpy: expected 3 numbers [rad]");
  return p;
}

geometry_msgs::TransformStamped transform(const std::string& parent, const std::string& child, const urdf::Pose& pose) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = pose.position.x;
  t.transform.translation.y = pose.position.y;
  t.transform.translation.z = pose.position.z;
  t.transform.rotation.x = pose.rotation.x;
  t.transform.rotation.y = pose.rotation.y;
  t.transform.rotation.z = pose.rotation.z;
  t.transform.rotation.w = pose.rotation.w;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "static_robot_tf");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    const Params params = readParameters(nh, pnh);
    urdf::Model model;
    if (!model.initString(params.robot_description)) throw std::runtime_error("robot_description: not a valid URDF");
    const auto frame = [&params](const std::string& link) {
      return params.prefix.empty() ? link : params.prefix + "/" + link;
    };

    std::vector<geometry_msgs::TransformStamped> transforms;
    urdf::Pose base;
    base.position = urdf::Vector3(params.xyz[0], params.xyz[1], params.xyz[2]);
    base.rotation.setFromRPY(params.rpy[0], params.rpy[1], params.rpy[2]);
    transforms.push_back(transform(params.parent_frame, frame(model.getRoot()->name), base));
    for (const auto& entry : model.joints_) {
      const urdf::Joint& joint = *entry.second;
      transforms.push_back(transform(frame(joint.parent_link_name), frame(joint.child_link_name),
                                     joint.parent_to_joint_origin_transform));
    }

    tf2_ros::StaticTransformBroadcaster broadcaster;
    broadcaster.sendTransform(transforms);
    ROS_INFO_STREAM("static_robot_tf: published " << transforms.size() << " static transforms of '" << model.getName()
                                                  << "' at zero configuration under " << params.parent_frame);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("static_robot_tf: " << e.what());
    return 1;
  }
  return 0;
}
