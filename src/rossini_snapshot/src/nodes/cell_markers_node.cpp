/// @file cell_markers_node.cpp
/// cell_markers: loads a cell file (rossini_core::loadCell) and publishes its static geometry, work areas,
/// objects and cameras once as a latched visualization_msgs/MarkerArray on kCellMarkers.
/// Parameters: ~cell (required, path of cells/<cell>.yaml), ~description_dir (default: the
/// rossini_description package directory, where the cell's robot models are looked up).
#include "rossini_snapshot/markers.h"

#include <ros/package.h>
#include <ros/ros.h>
#include <rossini_ros/topics.h>

#include <stdexcept>
#include <string>

namespace {

/// Parameters of cell_markers.
struct Params {
  std::string cell;             ///< ~cell: path of the cell file
  std::string description_dir;  ///< ~description_dir: rossini_description directory
};

Params readParameters(const ros::NodeHandle& pnh) {
  Params p;
  if (!pnh.getParam("cell", p.cell) || p.cell.empty())
    throw std::runtime_error("~cell (" + pnh.resolveName("cell") +
                             "): required, the path of a cell file (cells/<cell>.yaml)");
  p.description_dir = ros::package::getPath("rossini_description");
  if (pnh.hasParam("description_dir") && !pnh.getParam("description_dir", p.description_dir))
    throw std::runtime_error("~description_dir: must be a string (directory)");
  if (p.description_dir.empty())
    throw std::runtime_error("~description_dir: not set and the rossini_description package was not found");
  return p;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "cell_markers");
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");
  try {
    const Params params = readParameters(pnh);
    const rossini_core::CellDescription cell = rossini_core::loadCell(params.cell, params.description_dir);
    ros::Publisher publisher =
        nh.advertise<visualization_msgs::MarkerArray>(rossini_ros::topics::kCellMarkers, 1, true);
    const visualization_msgs::MarkerArray markers = rossini_snapshot::cellMarkers(cell);
    publisher.publish(markers);
    ROS_INFO_STREAM("cell_markers: published " << markers.markers.size() << " markers of cell '" << cell.name << "' on "
                                               << rossini_ros::topics::kCellMarkers);
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("cell_markers: " << e.what());
    return 1;
  }
  return 0;
}
