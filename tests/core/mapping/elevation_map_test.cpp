// Tests core/mapping/elevation_map.hpp: terrain layers (slope, step, roughness, h, mask) on known
// geometry, and the live update from points.
#include "core/mapping/elevation_map.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

Scenario ramp_and_plank() {
  Scenario s;
  s.name = "t";
  s.bounds.min = Eigen::Vector2d(-5, -3);
  s.bounds.max = Eigen::Vector2d(5, 3);
  s.terrain.emplace_back(Ramp{Eigen::Vector2d(-3.3, 0.0), Eigen::Vector2d(-1.5, 0.0), 0.35, 0.3});
  s.terrain.emplace_back(Plank{Eigen::Vector2d(-1.5, 0.0), Eigen::Vector2d(1.5, 0.0), 0.35, 0.3});
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(0.0, -0.5, 0.075), Eigen::Vector3d(3.0, 0.6, 0.15), 0.0});
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(3.5, 2.0, 2.0), Eigen::Vector3d(1.0, 1.0, 0.5), 0.0});  // overhang
  return s;
}

TEST(ElevationMap, FlatGroundIsFreeOfCost) {
  ElevationMap map({0, 0}, {4, 4}, MappingParams{});
  EXPECT_EQ(map.nx(), 40);
  EXPECT_EQ(map.ny(), 40);
  for (int j = 0; j < map.ny(); ++j) {
    for (int i = 0; i < map.nx(); ++i) {
      ASSERT_TRUE(map.traversable(i, j));
      ASSERT_DOUBLE_EQ(map.terrain_cost(i, j), 0.0);
      ASSERT_DOUBLE_EQ(map.traversability(i, j), 1.0);
    }
  }
  EXPECT_THROW(ElevationMap({0, 0}, {0, 4}, MappingParams{}), std::invalid_argument);
}

TEST(ElevationMap, RampSlopePlankEdgesAndRubble) {
  const MappingParams p;
  ElevationMap map(ramp_and_plank().bounds.min, ramp_and_plank().bounds.max, p);
  map.fill_from_scenario(ramp_and_plank(), {});
  auto at = [&](double x, double y) { return map.cell_of({x, y}); };
  // Ramp centre line: slope atan(0.3 / 1.8), no step beyond two cells of rise, traversable.
  const Eigen::Vector2i r = at(-2.4, 0.02);
  EXPECT_NEAR(map.slope(r.x(), r.y()), std::atan(0.3 / 1.8), 0.01);
  EXPECT_TRUE(map.traversable(r.x(), r.y()));
  EXPECT_GT(map.terrain_cost(r.x(), r.y()), 0.0);
  // Plank: centre cells traversable, edge cells (0.3 m drop beside them) not.
  const Eigen::Vector2i c = at(0.0, 0.02), e = at(0.0, 0.16);
  EXPECT_TRUE(map.traversable(c.x(), c.y()));
  EXPECT_FALSE(map.traversable(e.x(), e.y()));
  EXPECT_NEAR(map.ground(c.x(), c.y()), 0.3, 1e-12);
  // The plank's narrowness costs: h on its centre line > 0, h on the open floor = 0.
  EXPECT_GT(map.terrain_cost(c.x(), c.y()), 0.2);
  const Eigen::Vector2i f = at(-4.0, -2.0);
  EXPECT_DOUBLE_EQ(map.terrain_cost(f.x(), f.y()), 0.0);
  // Rubble raises the surface, not the ground; the overhang is dropped.
  const Eigen::Vector2i b = at(0.0, -0.5);
  EXPECT_NEAR(map.surface(b.x(), b.y()), 0.15, 1e-12);
  EXPECT_NEAR(map.ground(b.x(), b.y()), 0.0, 1e-12);
  const Eigen::Vector2i o = at(3.5, 2.0);
  EXPECT_NEAR(map.surface(o.x(), o.y()), 0.0, 1e-12);
}

TEST(ElevationMap, LiveUpdateFromPoints) {
  ElevationMap map({0, 0}, {6, 6}, MappingParams{});
  std::vector<Eigen::Vector3d> points;
  for (double x = 0.02; x < 6.0; x += 0.05) {
    for (double y = 0.02; y < 6.0; y += 0.05) {
      const bool on_box = x > 2.0 && x < 3.0 && y > 2.0 && y < 3.0;
      points.emplace_back(x, y, on_box ? 0.5 : 0.0);
    }
  }
  const CellBox changed = map.insert_point_cloud(points);
  EXPECT_FALSE(changed.empty());
  const Eigen::Vector2i in = map.cell_of({2.5, 2.5}), edge = map.cell_of({2.02, 2.5}), out = map.cell_of({1.0, 1.0});
  EXPECT_NEAR(map.surface(in.x(), in.y()), 0.5, 1e-12);
  EXPECT_FALSE(map.traversable(edge.x(), edge.y()));  // 0.5 m step
  EXPECT_TRUE(map.traversable(out.x(), out.y()));
  // Re-observing the cell at floor level (the box moved away) lowers it again.
  std::vector<Eigen::Vector3d> floor;
  for (double x = 2.02; x < 3.0; x += 0.05) {
    for (double y = 2.02; y < 3.0; y += 0.05) floor.emplace_back(x, y, 0.0);
  }
  (void)map.insert_point_cloud(floor);
  EXPECT_NEAR(map.surface(in.x(), in.y()), 0.0, 1e-12);
  EXPECT_TRUE(map.traversable(edge.x(), edge.y()));
}

}  // namespace
}  // namespace ptnav
