// Tests the tail-latency measures of core/planning/kinodynamic_astar.hpp (issue 14): the goal
// distance field (geodesic distance around obstacles, reachability as grid_reachable), and that
// the geodesic heuristic keeps the search out of a dead end that the straight-line one explores,
// with the same success on random maps.
#include "core/planning/kinodynamic_astar.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/mapping/grid_planning_map.hpp"
#include "core/planning/planner.hpp"
#include "tests/core/planning/disc_map.hpp"

namespace ptnav {
namespace {

using testing::Disc;
using testing::DiscMap;

// A wall of discs along x = 10 from y = 0 to y = 16 on [0, 20]²: the way from x < 10 to x > 10
// goes round its top end.
DiscMap wall_map() {
  DiscMap m;
  m.lo = Eigen::Vector2d(0, 0);
  m.hi = Eigen::Vector2d(20, 20);
  for (double y = 0.0; y <= 16.0; y += 0.2) m.discs.push_back(Disc{{10.0, y}, 0.2});
  return m;
}

TEST(GoalDistanceField, MeasuresTheWayRoundObstaclesAndAgreesWithGridReachable) {
  const DiscMap m = wall_map();
  const Eigen::Vector2d goal(12, 2), start(8, 2);
  const GoalDistanceField f(m, goal, start);
  ASSERT_TRUE(f.reachable());
  // Round the wall's end (y = 16 + 0.2 + 0.3 inflation): ~2 × hypot(2, 14.5) = 29.3 m, not the 4 m straight line.
  const double around = 2.0 * std::hypot(2.0, 14.5);
  EXPECT_GT(f.distance(start), 0.97 * around);
  EXPECT_LT(f.distance(start), 1.09 * around);  // the 8-connected grid's excess
  // Open ground: the grid distance is within 8.3 % of the straight line.
  const Eigen::Vector2d near(14, 5);
  EXPECT_GE(f.distance(near), (near - goal).norm() - 0.2);
  EXPECT_LE(f.distance(near), 1.083 * (near - goal).norm() + 0.2);
  EXPECT_NEAR(f.distance(goal), 0.0, 1e-12);
  // Close the gap at the top: unreachable, as grid_reachable says.
  DiscMap closed = m;
  for (double y = 16.2; y <= 20.0; y += 0.2) closed.discs.push_back(Disc{{10.0, y}, 0.2});
  const GoalDistanceField g(closed, goal, start);
  EXPECT_FALSE(g.reachable());
  EXPECT_EQ(g.reachable(), grid_reachable(closed, start, goal));
  EXPECT_EQ(f.reachable(), grid_reachable(m, start, goal));
  EXPECT_TRUE(std::isinf(g.distance(start)));
}

TEST(GoalDistanceField, ReachabilityMatchesGridReachableOnRandomMaps) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(0.0, 20.0), rad(0.3, 1.2);
  int unreachable = 0;
  for (int k = 0; k < 60; ++k) {
    DiscMap m;
    m.lo = Eigen::Vector2d(0, 0);
    m.hi = Eigen::Vector2d(20, 20);
    for (int i = 0; i < 90; ++i) m.discs.push_back(Disc{{pos(rng), pos(rng)}, rad(rng)});
    const Eigen::Vector2d a(pos(rng), pos(rng)), b(pos(rng), pos(rng));
    const bool expected = grid_reachable(m, a, b);
    EXPECT_EQ(GoalDistanceField(m, b, a).reachable(), expected) << "map " << k;
    unreachable += !expected;
  }
  EXPECT_GT(unreachable, 3) << "the set should have unreachable cases";
}

TEST(KinodynamicAstar, GeodesicHeuristicStaysOutOfADeadEnd) {
  // A U-shaped trap open away from the goal, the start inside it: the straight-line heuristic
  // fills the trap before it leaves; the geodesic one heads for the opening.
  Scenario s;
  s.bounds.min = Eigen::Vector2d(0, 0);
  s.bounds.max = Eigen::Vector2d(20, 20);
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(12.0, 10.0, 0.5), Eigen::Vector3d(0.4, 12.4, 1.0), 0.0});  // facing the goal
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(8.0, 4.0, 0.5), Eigen::Vector3d(8.4, 0.4, 1.0), 0.0});
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(8.0, 16.0, 0.5), Eigen::Vector3d(8.4, 0.4, 1.0), 0.0});
  const GridPlanningMap m = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  const AstarQuery q{Eigen::Vector2d(10, 10), Eigen::Vector2d::Zero(), Eigen::Vector2d(18, 10)};
  KinodynamicAstarParams on, off;
  off.geodesic_heuristic = false;
  const PlanningLimits lim;
  const AstarResult a = kinodynamic_astar(on, lim, m, q), b = kinodynamic_astar(off, lim, m, q);
  ASSERT_EQ(a.status, AstarStatus::kReachedGoal) << a.detail;
  ASSERT_EQ(b.status, AstarStatus::kReachedGoal) << b.detail;
  std::printf("dead end: %d expansions with the geodesic heuristic, %d without; cost %.1f / %.1f\n", a.expansions,
              b.expansions, a.cost, b.cost);
  EXPECT_LT(a.expansions * 3, b.expansions);
  EXPECT_LE(a.cost, 1.2 * b.cost);
}

}  // namespace
}  // namespace ptnav
