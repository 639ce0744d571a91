/// @file robot_bases.h
/// Robot base poses from TF instead of the cell file (issue 20 item 4), read the same way by every layer that
/// places a robot's links in the cell (RS4, the safety shells, the execution layer, the ground-truth check).
///
/// Parameters (private, of the node or nodelet):
/// - `~robot_base_from_tf` (bool, default false): take every robot's base pose from TF;
/// - `~robot_base_frames` (map robot name -> TF frame, optional): the frame of each robot's base; default
///   `<robot>/<root link of its model>` (the names rossini's simulator and robot_state_publisher with a tf_prefix use);
/// - `~tf_timeout` (double [s] of wall time, default 5.0): how long to wait for each transform.
///
/// The transform is looked up once, at start (a fixed base; the mobile controllers track their base themselves).
/// A missing transform is an error: the node must not start with a robot it places by guess.
#pragma once

#include <rossini_core/description.h>

#include <ros/node_handle.h>

#include <string>
#include <vector>

namespace rossini_ros {

/// Replaces the base pose of every robot of `cell` by TF's when `~robot_base_from_tf` is true (nothing otherwise).
/// Returns one line per robot for the node's log: the frames, the pose from TF and the cell file's.
/// @throws std::runtime_error naming the parameter, the frames and the wait when a transform is not in TF.
std::vector<std::string> applyRobotBasesFromTf(rossini_core::CellDescription& cell, const ros::NodeHandle& pnh,
                                               const std::string& description_dir);

}  // namespace rossini_ros
