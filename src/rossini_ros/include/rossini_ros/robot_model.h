/// @file robot_model.h
/// The robot model a layer places in the cell (issue 20 item 4): rossini_description's robots/<model>.yaml with its
/// URDF, or the cell's own URDF (a user's robot_description) with that model's metadata. Read the same way by RS4,
/// the safety shells and the execution layer.
///
/// Parameters (private, of the node or nodelet):
/// - `~robot_description` (string, default empty): the name of the parameter that holds the cell's URDF, e.g.
///   `/robot_description`; empty: rossini_description's URDF of the model;
/// - `~robot_capsules` (string, default `collision`): where the link capsules come from with that URDF: `collision`
///   encloses every collision element of the chain's links in one capsule (cylinders, boxes, spheres, STL meshes;
///   `package://` meshes are found with rospack), anything else is the path of a capsule side file
///   (rossini_core::loadCapsuleFile).
/// The URDF's chain must have the model's joints in its order and its home within its limits.
#pragma once

#include <rossini_core/description.h>

#include <ros/node_handle.h>

#include <string>

namespace rossini_ros {

/// robots/<model>.yaml of `description_dir`, on the URDF named by `~robot_description` when `use_cell_urdf` and that
/// parameter is set. `said` (if given) receives one line for the log: which URDF and which capsules.
/// @throws std::runtime_error naming the parameter, the URDF's source and what does not fit.
rossini_core::RobotModel robotModelFor(const ros::NodeHandle& pnh, const std::string& description_dir,
                                       const std::string& model, bool use_cell_urdf = true,
                                       std::string* said = nullptr);

/// A mesh filename of a URDF (`package://pkg/path`, `file:///path`, a path) as a path (rospack for packages).
/// @throws std::runtime_error naming the package when rospack does not know it.
std::string meshPath(const std::string& filename);

}  // namespace rossini_ros
