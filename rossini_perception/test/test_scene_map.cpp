// Semantic scene map: moved (beyond the tolerance), missing and damaged objects raise events.
#include "rossini_perception/scene_map.h"

#include <gtest/gtest.h>

using namespace rossini_perception;

namespace {
std::vector<ObjectObservation> asInCell(const rossini_core::CellDescription& cell) {
  std::vector<ObjectObservation> obs;
  for (const auto& o : cell.objects) obs.push_back({o.id, o.pose.isometry(), false});
  return obs;
}
}  // namespace

TEST(SceneMap, StatusChangesAreEvents) {
  const std::string dir = ROSSINI_DESCRIPTION_DIR;
  const auto cell = rossini_core::loadCell(dir + "/cells/lab.yaml", dir);
  SceneMap map(cell, SceneMap::Params{});
  ASSERT_EQ(map.objects().size(), cell.objects.size());
  auto obs = asInCell(cell);
  EXPECT_TRUE(map.observe(obs).empty());

  // 0.019 m: within the 0.02 m tolerance; 0.021 m: moved.
  std::size_t circle = 0;
  while (obs[circle].id != "shape_circle") ++circle;
  obs[circle].pose.translation().x() += 0.019;
  EXPECT_TRUE(map.observe(obs).empty());
  obs[circle].pose.translation().x() += 0.002;
  auto ev = map.observe(obs);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].id, "shape_circle");
  EXPECT_EQ(ev[0].to, ObjectStatus::Moved);
  EXPECT_NE(ev[0].description.find("ok -> moved"), std::string::npos) << ev[0].description;
  EXPECT_NEAR(map.objects()[circle].pose.translation().x(), cell.objects[circle].pose.xyz.x() + 0.021, 1e-12);

  // Rotation beyond 0.1 rad is a move too; back in place is ok again.
  obs = asInCell(cell);
  obs[0].pose.rotate(Eigen::AngleAxisd(0.15, rossini_core::Vec3::UnitZ()));
  ev = map.observe(obs);
  ASSERT_EQ(ev.size(), 2u);  // shape_circle back to ok, obs[0] moved
  obs = asInCell(cell);
  EXPECT_EQ(map.observe(obs).size(), 1u);

  // Missing and damaged.
  obs.erase(obs.begin() + static_cast<long>(circle));
  obs[1].damaged = true;
  std::vector<std::string> unknown;
  obs.push_back({"stranger", Eigen::Isometry3d::Identity(), false});
  ev = map.observe(obs, &unknown);
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(unknown, std::vector<std::string>{"stranger"});
  for (const auto& e : ev) {
    if (e.id == "shape_circle")
      EXPECT_EQ(e.to, ObjectStatus::Missing);
    else
      EXPECT_EQ(e.to, ObjectStatus::Damaged);
  }
  EXPECT_EQ(statusName(ObjectStatus::Damaged), "damaged");
}
