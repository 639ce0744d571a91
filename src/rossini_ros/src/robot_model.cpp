#include "rossini_ros/robot_model.h"

#include "rossini_ros/params.h"

#include <ros/names.h>
#include <ros/package.h>

#include <stdexcept>

namespace rossini_ros {

std::string meshPath(const std::string& filename) {
  const std::string package = "package://", file = "file://";
  if (filename.rfind(file, 0) == 0) return filename.substr(file.size());
  if (filename.rfind(package, 0) != 0) return filename;
  const std::string rest = filename.substr(package.size());
  const std::size_t slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  const std::string dir = ros::package::getPath(name);
  if (dir.empty()) throw std::runtime_error("mesh " + filename + ": package '" + name + "' is not found");
  return slash == std::string::npos ? dir : dir + rest.substr(slash);
}

rossini_core::RobotModel robotModelFor(const ros::NodeHandle& pnh, const std::string& description_dir,
                                       const std::string& model, bool use_cell_urdf, std::string* said) {
  rossini_core::RobotModel m = rossini_core::loadRobotModel(description_dir, model);
  const std::string param = optionalParam<std::string>(pnh, "robot_description", "");
  const std::string capsules = optionalParam<std::string>(pnh, "robot_capsules", "collision");
  if (param.empty() || !use_cell_urdf) {
    if (said) *said = "robot model " + model + " on rossini_description's URDF " + m.urdf_path;
    return m;
  }
  // Relative names resolve in the namespace of the node (of the nodelet: its name's), as the layers' other names.
  const ros::NodeHandle nh(ros::names::parentNamespace(pnh.getNamespace()));
  std::string urdf;
  if (!nh.getParam(param, urdf) || urdf.empty())
    throw std::runtime_error("parameter " + pnh.resolveName("robot_description") + " names " + nh.resolveName(param) +
                             ", which holds no URDF");
  rossini_core::CapsuleSource source;
  if (capsules == "collision") {
    source.kind = rossini_core::CapsuleSource::Kind::Collision;
    source.resolve_mesh = meshPath;
  } else {
    source = rossini_core::loadCapsuleFile(capsules);
  }
  try {
    m = rossini_core::withUrdf(m, urdf, nh.resolveName(param), source);
  } catch (const std::exception& e) {
    throw std::runtime_error("parameter " + pnh.resolveName("robot_description") + ": " + e.what());
  }
  if (said)
    *said = "robot model " + model + " on the URDF of " + nh.resolveName(param) + ", " +
            std::to_string(m.chain().linkCapsules().size()) + " link capsules from " +
            (capsules == "collision" ? std::string("its collision geometry") : capsules);
  return m;
}

}  // namespace rossini_ros
