# An excerpt of ros/rosdistro, the rosdep index, for the keys of rossini's package.xml files as ROS Noetic reads
# them (tools/check_packaging.py, check noetic_keys: every key must be here). The index needs the network; this
# excerpt was read on 2026-12-24 from stored copies of the three files at the commits below, each read to its end.
# noetic_packages: the repository of noetic/distribution.yaml whose release carries the package, and its release
# version at that commit. system_keys: the key's rule in rosdep/base.yaml or python.yaml for Ubuntu focal (Noetic's
# platform) and Debian bookworm (this machine; deps/rosdep/debian-system.yaml must name the same packages).
# A rule given as a plain list applies to every release. When a package.xml gains a key, add its entry from the
# index (or the check fails naming the key).
source:
  distribution: {repo: ros/rosdistro, path: noetic/distribution.yaml, commit: 0004b57a6796a9ba0b05e73bc74c7af658da6181}
  base: {repo: ros/rosdistro, path: rosdep/base.yaml, commit: 8f8e55cd3a6f055e591c8911156d447c3fcc5595}
  python: {repo: ros/rosdistro, path: rosdep/python.yaml, commit: 662921b91a9cc80a2a6af180a73e7bc28eea040b}
noetic_packages:
  actionlib: {repository: actionlib, version: 1.13.2-1}
  actionlib_msgs: {repository: common_msgs, version: 1.13.1-1}
  catkin: {repository: catkin, version: 0.8.10-1}
  diagnostic_msgs: {repository: common_msgs, version: 1.13.1-1}
  diagnostic_updater: {repository: diagnostics, version: 1.11.0-1}
  dynamic_reconfigure: {repository: dynamic_reconfigure, version: 1.7.1-1}
  fcl: {repository: fcl, version: 0.6.1-3}
  geometry_msgs: {repository: common_msgs, version: 1.13.1-1}
  message_generation: {repository: message_generation, version: 0.4.1-1}
  message_runtime: {repository: message_runtime, version: 0.4.13-1}
  nodelet: {repository: nodelet_core, version: 1.10.2-1}
  octomap: {repository: octomap, version: 1.9.7-1}
  ompl: {repository: ompl, version: 1.5.2-1}
  pluginlib: {repository: pluginlib, version: 1.13.0-1}
  rosbag: {repository: ros_comm, version: 1.15.14-1}
  roscpp: {repository: ros_comm, version: 1.15.14-1}
  rosgraph_msgs: {repository: ros_comm_msgs, version: 1.11.3-1}
  roslaunch: {repository: ros_comm, version: 1.15.14-1}
  roslib: {repository: ros, version: 1.15.8-1}
  rospy: {repository: ros_comm, version: 1.15.14-1}
  rostest: {repository: ros_comm, version: 1.15.14-1}
  rviz: {repository: rviz, version: 1.14.13-1}
  sensor_msgs: {repository: common_msgs, version: 1.13.1-1}
  std_msgs: {repository: std_msgs, version: 0.5.13-1}
  std_srvs: {repository: ros_comm_msgs, version: 1.11.3-1}
  tf2_eigen: {repository: geometry2, version: 0.7.5-1}
  tf2_ros: {repository: geometry2, version: 0.7.5-1}
  trajectory_msgs: {repository: common_msgs, version: 1.13.1-1}
  urdf: {repository: urdf, version: 1.13.2-1}
  visualization_msgs: {repository: common_msgs, version: 1.13.1-1}
system_keys:
  eigen: {file: base.yaml, ubuntu_focal: [libeigen3-dev], debian_bookworm: [libeigen3-dev]}
  glpk: {file: base.yaml, ubuntu_focal: [libglpk-dev], debian_bookworm: [libglpk-dev]}
  gtest: {file: base.yaml, ubuntu_focal: [libgtest-dev], debian_bookworm: [libgtest-dev]}
  liborocos-kdl-dev: {file: base.yaml, ubuntu_focal: [liborocos-kdl-dev], debian_bookworm: [liborocos-kdl-dev]}
  libpcl-all-dev: {file: base.yaml, ubuntu_focal: [libpcl-dev], debian_bookworm: [libpcl-dev]}
  liburdfdom-dev: {file: base.yaml, ubuntu_focal: [liburdfdom-dev], debian_bookworm: [liburdfdom-dev]}
  liburdfdom-tools: {file: base.yaml, ubuntu_focal: [liburdfdom-tools], debian_bookworm: [liburdfdom-tools]}
  python3-matplotlib: {file: python.yaml, ubuntu_focal: [python3-matplotlib], debian_bookworm: [python3-matplotlib]}
  python3-numpy: {file: python.yaml, ubuntu_focal: [python3-numpy], debian_bookworm: [python3-numpy]}
  python3-yaml: {file: python.yaml, ubuntu_focal: [python3-yaml], debian_bookworm: [python3-yaml]}
  qtbase5-dev: {file: base.yaml, ubuntu_focal: [qtbase5-dev], debian_bookworm: [qtbase5-dev]}
  xvfb: {file: base.yaml, ubuntu_focal: [xvfb], debian_bookworm: [xvfb]}
  yaml-cpp: {file: base.yaml, ubuntu_focal: [libyaml-cpp-dev], debian_bookworm: [libyaml-cpp-dev]}
