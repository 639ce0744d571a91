#include "rossini_snapshot/markers.h"
#include "rossini_snapshot/overlay.h"

#include <gtest/gtest.h>
#include <ros/package.h>

#include <QGuiApplication>

#include <cmath>
#include <limits>
#include <map>

namespace rs = rossini_snapshot;

TEST(Overlay, LinesBeforeAnyMessage) {
  const auto lines = rs::overlayLines({});
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "t = 0.000 s");
  EXPECT_EQ(lines[1], "tasks: human n/a | robot -");
  EXPECT_EQ(lines[2], "alpha = n/a");
  EXPECT_EQ(lines[3], "d_min = n/a");
}

TEST(Overlay, LinesWithState) {
  rs::OverlayState s;
  s.sim_time = 12.3456;
  s.human_task = "3";
  s.robot_tasks = {"7", "5"};
  s.alpha = 0.4213;
  s.d_min = 0.8149;
  const auto lines = rs::overlayLines(s);
  EXPECT_EQ(lines[0], "t = 12.346 s");
  EXPECT_EQ(lines[1], "tasks: human 3 | robot 5, 7");
  EXPECT_EQ(lines[2], "alpha = 0.42");
  EXPECT_EQ(lines[3], "d_min = 0.815 m");

  s.human_task = "";
  s.d_min = std::numeric_limits<double>::infinity();
  s.separation_valid = false;
  s.stop = true;
  const auto flagged = rs::overlayLines(s);
  EXPECT_EQ(flagged[1], "tasks: human - | robot 5, 7");
  EXPECT_EQ(flagged[3], "d_min = inf (no human) [invalid] [STOP]");
}

TEST(Overlay, LinesOfACbfController) {
  rs::OverlayState s;
  s.sim_time = 14.2;
  s.cbf = rs::CbfOverlay{true, "pick", 0.15, 0.0812, 0.2131};
  const auto lines = rs::overlayLines(s);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[1], "CBF-QP on | mode pick");
  EXPECT_EQ(lines[2], "R = 0.15 m | |x_ee - centre| = 0.081 m");
  EXPECT_EQ(lines[3], "min h_s = 0.213 m");
  s.cbf->enabled = false;
  s.cbf->distance = std::numeric_limits<double>::quiet_NaN();
  s.cbf->min_safety_h = std::numeric_limits<double>::infinity();
  s.alpha = 0.5;  // with an execution layer too, both
  const auto both = rs::overlayLines(s);
  ASSERT_EQ(both.size(), 7u);
  EXPECT_EQ(both[1], "CBF-QP off | mode pick");
  EXPECT_EQ(both[2], "R = 0.15 m | |x_ee - centre| = n/a");
  EXPECT_EQ(both[3], "min h_s = n/a");
  EXPECT_EQ(both[5], "alpha = 0.50");
}

TEST(Overlay, DrawsInTheTopLeftCornerOnly) {
  QImage image(320, 240, QImage::Format_RGB32);
  image.fill(QColor(10, 200, 10));
  rs::drawOverlay(image, rs::overlayLines({}));
  int changed_top_left = 0;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 120; ++x) changed_top_left += image.pixel(x, y) != qRgb(10, 200, 10);
  EXPECT_GT(changed_top_left, 1000);
  for (int y = 120; y < 240; ++y)
    for (int x = 200; x < 320; ++x) ASSERT_EQ(image.pixel(x, y), qRgb(10, 200, 10)) << x << ", " << y;
}

TEST(Markers, CellMarkersPerNamespace) {
  const auto cell = rossini_core::loadCell(TEST_CELL, ros::package::getPath("rossini_description"));
  const auto markers = rs::cellMarkers(cell);
  std::map<std::string, int> count;
  for (const auto& m : markers.markers) {
    ++count[m.ns];
    EXPECT_EQ(m.header.frame_id, "world");
  }
  EXPECT_EQ(count["geometry"], 3);
  EXPECT_EQ(count["areas"], 2);
  EXPECT_EQ(count["area_labels"], 2);
  EXPECT_EQ(count["objects"], 1);
  EXPECT_EQ(count["cameras"], 1);
  EXPECT_EQ(count["camera_labels"], 1);
  const auto& bench = markers.markers.front();
  EXPECT_EQ(bench.type, visualization_msgs::Marker::CUBE);
  EXPECT_DOUBLE_EQ(bench.scale.x, 1.6);
  EXPECT_DOUBLE_EQ(bench.pose.position.z, 0.775);
}

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);  // fonts for drawOverlay
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
