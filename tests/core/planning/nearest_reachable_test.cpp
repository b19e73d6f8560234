// Tests core/planning/nearest_reachable.hpp: a goal behind a closed wall gives the free point
// nearest to it on the robot's side (checked against every free cell, and reachable by
// grid_reachable), a goal in the open its own cell, a start inside an obstacle's zone nothing.
#include "core/planning/nearest_reachable.hpp"

#include <gtest/gtest.h>

#include "core/mapping/grid_planning_map.hpp"
#include "core/planning/planner.hpp"

namespace ptnav {
namespace {

// 10 m x 10 m; a wall across x = 0 from y = -5 to 5 (closed) unless `gap`.
GridPlanningMap walled(bool gap) {
  Scenario s;
  s.name = "walled";
  s.bounds = {{-5.0, -5.0}, {5.0, 5.0}};
  BoxObstacle w;
  w.center = {0.0, gap ? -1.0 : 0.0, 0.5};
  w.size = {0.2, gap ? 8.0 : 10.0, 1.0};
  s.obstacles.emplace_back(w);
  return GridPlanningMap::from_scenario(s, {}, MappingParams{});
}

TEST(NearestReachable, AGoalBehindAClosedWallGivesTheNearestFreePointOnTheRobotsSide) {
  const GridPlanningMap map = walled(false);
  const Eigen::Vector2d start(-3.0, -2.0), goal(3.0, 1.0);
  ASSERT_FALSE(grid_reachable(map, start, goal));
  const std::optional<Eigen::Vector2d> p = nearest_reachable(map, start, goal);
  ASSERT_TRUE(p.has_value());
  EXPECT_FALSE(map.in_collision(*p));
  EXPECT_TRUE(grid_reachable(map, start, *p));
  EXPECT_LT(p->x(), 0.0) << "on the robot's side of the wall";
  EXPECT_NEAR(p->y(), 1.0, 0.051) << "level with the goal";
  // No free cell on the robot's side is nearer the goal (every cell checked).
  const double d = (*p - goal).norm();
  for (double x = -4.95; x < 0.0; x += 0.1)
    for (double y = -4.95; y < 5.0; y += 0.1) {
      const Eigen::Vector2d q(x, y);
      if (!map.in_collision(q)) EXPECT_GE((q - goal).norm(), d - 1e-9) << x << ", " << y;
    }
}

TEST(NearestReachable, AReachableGoalIsItsOwnCellAndAStartInAnObstacleGetsNothing) {
  const GridPlanningMap map = walled(true);  // a gap at y > 3
  const Eigen::Vector2d goal(3.0, 1.0);
  const std::optional<Eigen::Vector2d> p = nearest_reachable(map, {-3.0, -2.0}, goal);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT((*p - goal).norm(), 0.071);  // the goal's cell centre
  EXPECT_FALSE(nearest_reachable(map, {0.05, 0.0}, goal).has_value());  // in the wall's safety zone
}

}  // namespace
}  // namespace ptnav
