cmake_minimum_required(VERSION 3.10)
project(rossini_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs actionlib_msgs)

add_message_files(FILES
  Capsule.msg
  CbfMode.msg
  CbfState.msg
  CapsuleArray.msg
  HumanCommand.msg
  HumanSkeleton.msg
  HumanState.msg
  LinkSeparation.msg
  Octomap.msg
  PredictableState.msg
  ScalingState.msg
  SceneObject.msg
  SceneObjects.msg
  Schedule.msg
  ScheduleLevel.msg
  Separation.msg
  SimFault.msg
  TaskEvent.msg
  TaskProgress.msg)
add_service_files(FILES
  AssignJob.srv
  BoundingBoxQuery.srv
  Snapshot.srv
  TaskStatus.srv)
add_action_files(FILES
  ExecuteTask.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs actionlib_msgs)

