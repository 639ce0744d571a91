/// @file snapshot_renderer_node.cpp
/// snapshot_renderer_app: the Qt application around SnapshotRenderer. Start it through the
/// scripts/snapshot_renderer wrapper, which provides an X display (Xvfb) when none is set.
#include "rossini_snapshot/snapshot_renderer.h"

#include <ros/ros.h>

#include <QApplication>
#include <QTimer>

#include <exception>

int main(int argc, char** argv) {
  ros::init(argc, argv, "snapshot_renderer");
  QApplication app(argc, argv);
  ros::NodeHandle nh;
  ros::NodeHandle pnh("~");

  rossini_snapshot::Params params;
  try {
    params = rossini_snapshot::readParameters(pnh);
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("snapshot_renderer: bad parameter: " << e.what());
    return 1;
  }

  try {
    rossini_snapshot::SnapshotRenderer renderer(params, nh);
    QObject::connect(&renderer, &rossini_snapshot::SnapshotRenderer::finished, &app, &QApplication::quit);
    QTimer shutdown_check;
    QObject::connect(&shutdown_check, &QTimer::timeout, [&app] {
      if (!ros::ok()) app.quit();
    });
    shutdown_check.start(100);
    return app.exec();
  } catch (const std::exception& e) {
    ROS_FATAL_STREAM("snapshot_renderer: " << e.what());
    return 1;
  }
}
