// Tests core/mapping/elevation_map.hpp: terrain layers (slope, step, roughness, h, mask) on known
// geometry, the live update from points, and the traversability rules the bridge needs (a ramp is
// not a step, 0.15 m rubble is, the 0.35 m plank's middle is free, unseen cells make no steps).
#include "core/mapping/elevation_map.hpp"

#include "core/mapping/grid_planning_map.hpp"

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
  // Live fusion keeps the highest return (static world): a later scan that sees the cell only at
  // floor level (a beam grazing the box's foot) does not lower its top.
  std::vector<Eigen::Vector3d> floor;
  for (double x = 2.02; x < 3.0; x += 0.05) {
    for (double y = 2.02; y < 3.0; y += 0.05) floor.emplace_back(x, y, 0.0);
  }
  (void)map.insert_point_cloud(floor);
  EXPECT_NEAR(map.surface(in.x(), in.y()), 0.5, 1e-12);
  EXPECT_FALSE(map.traversable(edge.x(), edge.y()));
}

// A straight ramp of the given rise over `run` metres along +x from x = 0, 2 m wide.
Scenario ramp_only(double run, double rise) {
  Scenario s;
  s.name = "ramp";
  s.bounds.min = Eigen::Vector2d(-2, -2);
  s.bounds.max = Eigen::Vector2d(4, 2);
  s.terrain.emplace_back(Ramp{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(run, 0.0), 2.0, rise});
  return s;
}

TEST(ElevationMap, ARampIsNotAStep) {
  // The step is the largest difference to an 8-neighbour: res·tanθ on a slope θ along a grid axis
  // (at most res·√2·tanθ in any direction). Over a 3 × 3 window max − min would be twice that: a
  // 36.9° ramp (0.3 m over 0.4 m) would show 0.15 m, above the 0.12 m step limit, though it is a
  // walkable slope (below slope_critical = pi/4).
  const MappingParams p;
  for (const auto& [run, rise] : {std::pair{1.8, 0.3}, std::pair{0.4, 0.3}}) {
    ElevationMap map({-2, -2}, {4, 2}, p);
    map.fill_from_scenario(ramp_only(run, rise), {});
    const Eigen::Vector2i c = map.cell_of({0.5 * run, 0.02});
    const double expected = p.resolution * rise / run;
    EXPECT_NEAR(map.step(c.x(), c.y()), expected, 1e-9) << "ramp " << rise << " over " << run;
    EXPECT_LT(map.step(c.x(), c.y()), p.step_critical);
    EXPECT_NEAR(map.slope(c.x(), c.y()), std::atan(rise / run), 1e-6);
    EXPECT_TRUE(map.traversable(c.x(), c.y())) << "ramp " << rise << " over " << run;
  }
}

TEST(ElevationMap, RubbleStaysAStepAndThePlankCentreIsTraversable) {
  // The bridge cross-section: plank 0.35 m wide, 0.3 m high; 0.15 m rubble beside it.
  Scenario s = ramp_and_plank();
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(0.0, 0.5, 0.075), Eigen::Vector3d(3.0, 0.6, 0.15), 0.0});
  GridPlanningMap grid = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  const ElevationMap& map = grid.elevation();
  // Robot on the floor next to the rubble (0.15 m > step_critical above it): blocked.
  EXPECT_TRUE(grid.in_collision({0.0, -1.2}));
  const Eigen::Vector2i rubble = map.cell_of({0.0, -0.5});
  EXPECT_TRUE(grid.obstacle(rubble.x(), rubble.y()));  // exact map: its top is surface, not ground
  // The plank's two middle cells are free for the robot centre, its edge cells are not: the
  // planner keeps the centre within ±0.1 m of the middle of a 0.35 m plank.
  for (const double y : {-0.05, 0.05}) EXPECT_FALSE(grid.in_collision({0.0, y})) << y;
  for (const double y : {-0.15, 0.15}) EXPECT_TRUE(grid.in_collision({0.0, y})) << y;
  // Reachable along its whole length.
  for (double x = -1.45; x <= 1.35; x += 0.05) ASSERT_FALSE(grid.in_collision({x, 0.02})) << x;  // (no east ramp here)
}

// Live map: what a 16-beam LiDAR leaves of the plank from a few metres: the rings cross it in
// short strips; the cells between are unseen.
TEST(ElevationMap, UnseenCellsAreNotSteps) {
  const MappingParams p;
  GridPlanningMap grid(ElevationMap({-3, -2}, {3, 2}, p));
  std::vector<Eigen::Vector3d> pts;
  for (const double x : {-1.0, 0.0, 1.0}) {           // three ring crossings, 0.1 m long each
    for (double y = -0.6; y <= 0.6; y += 0.02) {
      const double z = std::abs(y) < 0.175 ? 0.3 : 0.15;  // plank top, rubble beside
      for (double dx = 0.01; dx < 0.1; dx += 0.03) pts.emplace_back(x + dx, y, z);
    }
  }
  grid.insert_point_cloud(pts);
  const ElevationMap& map = grid.elevation();
  const Eigen::Vector2i seen = map.cell_of({0.05, 0.05}), unseen = map.cell_of({0.5, 0.05});
  EXPECT_TRUE(map.known(seen.x(), seen.y()));
  EXPECT_FALSE(map.known(unseen.x(), unseen.y()));
  EXPECT_TRUE(map.traversable(seen.x(), seen.y()));  // its unseen neighbours along x are no step
  // The plank's middle is free from one crossing to the next (unknown cells take the plank's height).
  for (double x = -0.95; x <= 1.05; x += 0.05) ASSERT_FALSE(grid.in_collision({x, 0.05})) << x;
  // The seen rubble is still lower than the plank by more than a step: the plank's side cells are edges.
  const Eigen::Vector2i side = map.cell_of({0.05, 0.25});
  EXPECT_FALSE(map.traversable(side.x(), side.y()));
}

TEST(ElevationMap, AVerticalFaceInOneCellIsAStep) {
  // A wall's face seen edge-on: returns from 0 to 0.4 m in one cell, no neighbour seen yet.
  ElevationMap map({0, 0}, {2, 2}, MappingParams{});
  std::vector<Eigen::Vector3d> pts;
  for (double z = 0.0; z <= 0.4; z += 0.05) pts.emplace_back(1.05, 1.05, z);
  (void)map.insert_point_cloud(pts);
  const Eigen::Vector2i c = map.cell_of({1.05, 1.05});
  EXPECT_NEAR(map.span(c.x(), c.y()), 0.4, 1e-9);
  EXPECT_FALSE(map.traversable(c.x(), c.y()));
}

TEST(ElevationMap, OneCellGapIsBridgedWiderIsNot) {
  // A plank top (0.3 m) along x, hit everywhere except that one cell in its middle row shows the
  // floor (a cell straddling its side edge, seen only on its floor part).
  const MappingParams p;
  for (const int gap : {1, 2}) {
    ElevationMap map({-1, -1}, {1, 1}, p);
    std::vector<Eigen::Vector3d> pts;
    for (double x = -0.95; x < 1.0; x += 0.1) {
      for (double y = -0.15; y < 0.2; y += 0.1) {
        const bool hole = y > 0.1 && x > 0.0 && x < 0.1 * gap;
        pts.emplace_back(x, y, hole ? 0.0 : 0.3);
      }
    }
    (void)map.insert_point_cloud(pts);
    const Eigen::Vector2i beside = map.cell_of({0.05, 0.05});
    if (gap == 1) {
      EXPECT_TRUE(map.traversable(beside.x(), beside.y())) << "a 0.1 m gap is stepped over";
    } else {
      EXPECT_FALSE(map.traversable(beside.x(), beside.y())) << "a 0.2 m hole beside is a drop";
    }
  }
}

}  // namespace
}  // namespace ptnav
