# rosdep rules for the system (non-ROS) keys that rossini's package.xml files use, on Debian 12 (bookworm).
#
# Debian's own ROS (python3-rosdep2) ships rules for ROS packages only (/usr/share/python3-rosdep2/debian.yaml);
# the system keys are ros/rosdistro's rosdep/base.yaml and python.yaml, which need the network. These are the same
# keys, with the Debian package each one names there, so that tools/check_packaging.py can run rosdep and
# catkin_lint offline. Checked by that script: every key resolves and its package is installed, and each line names
# the Debian packages of the key's rule in deps/rosdep/noetic-index.yaml (the excerpt of ros/rosdistro).
eigen:
  debian: [libeigen3-dev]
glpk:
  debian: [libglpk-dev]
gtest:
  debian: [libgtest-dev]
libpcl-all-dev:
  debian: [libpcl-dev]
liburdfdom-tools:
  debian: [liburdfdom-tools]
python3-matplotlib:
  debian: [python3-matplotlib]
python3-numpy:
  debian: [python3-numpy]
python3-yaml:
  debian: [python3-yaml]
qtbase5-dev:
  debian: [qtbase5-dev]
xvfb:
  debian: [xvfb]
yaml-cpp:
  debian: [libyaml-cpp-dev]
