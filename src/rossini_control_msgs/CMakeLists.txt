cmake_minimum_required(VERSION 3.10)
project(rossini_control_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs actionlib_msgs trajectory_msgs)

add_message_files(FILES JointTolerance.msg)
add_action_files(FILES FollowJointTrajectory.action)
generate_messages(DEPENDENCIES std_msgs actionlib_msgs trajectory_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs actionlib_msgs trajectory_msgs)
