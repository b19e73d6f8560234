// Tests core/planning/kinodynamic_astar.hpp: success, collision-freedom and limits over seeded
// random cluttered maps (existence checked independently), bad inputs, the fast start (#184).
#include "core/planning/kinodynamic_astar.hpp"

#include <cstdio>

#include <gtest/gtest.h>

#include "core/mapping/grid_planning_map.hpp"
#include "tests/core/planning/random_scenarios.hpp"

namespace ptnav {
namespace {

using testing::min_footprint_distance;
using testing::path_exists;
using testing::random_scenario;

struct Check {
  double min_clearance{1e9};
  double max_speed{0.0};
  double max_acc{0.0};
  bool in_bounds{true};
};

// Samples the trajectory every dt and measures it against the exact geometry.
Check check_trajectory(const Scenario& s, const Trajectory& traj, double dt = 0.01) {
  Check c;
  const double T = traj.duration();
  for (double t = 0.0; t <= T + 1e-12; t += dt) {
    const Eigen::Vector2d p = traj.position(t);
    c.min_clearance = std::min(c.min_clearance, min_footprint_distance(s, p));
    c.max_speed = std::max(c.max_speed, traj.velocity(t).norm());
    c.max_acc = std::max(c.max_acc, traj.acceleration(t).norm());
    if ((p.array() < s.bounds.min.array()).any() || (p.array() > s.bounds.max.array()).any()) c.in_bounds = false;
  }
  return c;
}

TEST(KinodynamicAstar, RandomClutteredMapsSucceedCollisionFreeWithinLimits) {
  const MappingParams mp;
  const KinodynamicAstarParams ap;
  const PlanningLimits lim;
  const double required = mp.robot_radius + mp.safety_margin;
  // The planner's conservative grid needs R + res·√2 (+ a cell for the raster): check existence at that.
  const double exist_radius = required + mp.resolution * (std::sqrt(2.0) + 0.45) + 0.1;
  int maps = 0, solved = 0, skipped = 0, total_exp = 0;
  double worst_clear = 1e9, worst_v = 0.0, worst_a = 0.0, sum_T = 0.0;
  for (std::uint64_t seed = 1; maps < 200; ++seed) {
    const Scenario s = random_scenario(seed);
    const Eigen::Vector2d a = s.robot.start.head<2>(), b = s.goals[0].position;
    if (!path_exists(s, a, b, exist_radius, 0.1)) {
      ++skipped;
      continue;
    }
    ++maps;
    const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, mp);
    const AstarResult r = kinodynamic_astar(ap, lim, map, AstarQuery{a, Eigen::Vector2d::Zero(), b});
    total_exp += r.expansions;
    if (r.status != AstarStatus::kReachedGoal) {
      ADD_FAILURE() << "seed " << seed << ": " << to_string(r.status) << " " << r.detail;
      continue;
    }
    ++solved;
    const Check c = check_trajectory(s, r.trajectory);
    EXPECT_TRUE(c.in_bounds) << "seed " << seed;
    EXPECT_GE(c.min_clearance, required - 1e-9) << "seed " << seed;
    EXPECT_LE(c.max_speed, lim.v_max * (1 + 1e-6)) << "seed " << seed;
    EXPECT_LE(c.max_acc, lim.a_max * (1 + 1e-6)) << "seed " << seed;
    EXPECT_NEAR((r.trajectory.position(r.trajectory.duration()) - b).norm(), 0.0, 1e-6);
    EXPECT_NEAR(r.trajectory.velocity(r.trajectory.duration()).norm(), 0.0, 1e-6);
    worst_clear = std::min(worst_clear, c.min_clearance);
    worst_v = std::max(worst_v, c.max_speed);
    worst_a = std::max(worst_a, c.max_acc);
    sum_T += r.trajectory.duration();
  }
  std::printf("A*: %d/%d maps solved (%d unsolvable skipped), mean duration %.2f s, mean expansions %.0f, "
              "worst clearance %.3f m (required %.2f), max speed %.4f, max acc %.4f\n",
              solved, maps, skipped, sum_T / std::max(1, solved), static_cast<double>(total_exp) / maps, worst_clear,
              required, worst_v, worst_a);
  EXPECT_GE(solved, 198);  // >= 99 %
}


// A 20 x 20 m room with one box in the middle and, optionally, a closed ring of walls around (15, 15).
Scenario room(bool enclose_goal) {
  Scenario s;
  s.name = "room";
  s.bounds.min = Eigen::Vector2d(0, 0);
  s.bounds.max = Eigen::Vector2d(20, 20);
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(10, 10, 0.5), Eigen::Vector3d(2, 2, 1), 0.0});
  if (enclose_goal) {
    s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(15, 13, 0.5), Eigen::Vector3d(4.2, 0.2, 1), 0.0});
    s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(15, 17, 0.5), Eigen::Vector3d(4.2, 0.2, 1), 0.0});
    s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(13, 15, 0.5), Eigen::Vector3d(0.2, 4.2, 1), 0.0});
    s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(17, 15, 0.5), Eigen::Vector3d(0.2, 4.2, 1), 0.0});
  }
  return s;
}

AstarResult search(const PlanningMap& map, Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d v0 = {0, 0}) {
  return kinodynamic_astar(KinodynamicAstarParams{}, PlanningLimits{}, map, AstarQuery{a, v0, b});
}

TEST(KinodynamicAstar, BadInputsGetAClearStatus) {
  const GridPlanningMap map = GridPlanningMap::from_scenario(room(false), {}, MappingParams{});
  const AstarResult goal_in = search(map, {2, 2}, {10, 10});
  EXPECT_EQ(goal_in.status, AstarStatus::kGoalInCollision);
  EXPECT_NE(goal_in.detail.find("goal in collision"), std::string::npos);
  EXPECT_TRUE(goal_in.trajectory.empty());
  EXPECT_EQ(search(map, {10.5, 10}, {2, 2}).status, AstarStatus::kStartInCollision);
  EXPECT_EQ(search(map, {2, 2}, {25, 2}).status, AstarStatus::kGoalOutOfBounds);
  EXPECT_EQ(search(map, {-1, 2}, {5, 2}).status, AstarStatus::kStartInCollision);
  const AstarResult fast = search(map, {2, 2}, {18, 2}, {1.5, 0.0});
  EXPECT_EQ(fast.status, AstarStatus::kStartTooFast);
  EXPECT_NE(fast.detail.find("exceeds v_max"), std::string::npos);
  EXPECT_THROW((void)kinodynamic_astar(KinodynamicAstarParams{.m_u = 1}, PlanningLimits{}, map, AstarQuery{}),
               std::invalid_argument);
}

TEST(KinodynamicAstar, UnreachableGoalEndsWithNoPathOrBudget) {
  const GridPlanningMap map = GridPlanningMap::from_scenario(room(true), {}, MappingParams{});
  KinodynamicAstarParams p;
  p.max_expansions = 20000;
  const AstarResult r = kinodynamic_astar(p, PlanningLimits{}, map, AstarQuery{{2, 2}, {0, 0}, {15, 15}});
  EXPECT_TRUE(r.status == AstarStatus::kNoPath || r.status == AstarStatus::kBudgetExhausted) << to_string(r.status);
  EXPECT_TRUE(r.trajectory.empty());
  EXPECT_LE(r.expansions, p.max_expansions + 1);
  // The stop predicate is honoured too.
  int polls = 0;
  const AstarResult stopped = kinodynamic_astar(KinodynamicAstarParams{}, PlanningLimits{}, map,
                                                AstarQuery{{2, 2}, {0, 0}, {15, 15}}, [&] { return ++polls >= 3; });
  EXPECT_EQ(stopped.status, AstarStatus::kBudgetExhausted);
  EXPECT_LE(stopped.expansions, 3 * 64 + 1);
}

TEST(KinodynamicAstar, StartSlightlyAboveTheSpeedLimitIsSearchedNotRefused) {
  const Scenario s = room(false);
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  const PlanningLimits lim;
  for (const Eigen::Vector2d& v0 : {Eigen::Vector2d(1.05, 0.0), Eigen::Vector2d(0.0, 1.08), Eigen::Vector2d(-0.75, 0.75)}) {
    const AstarResult r = search(map, {2, 2}, {18, 18}, v0);
    ASSERT_EQ(r.status, AstarStatus::kReachedGoal) << r.detail;
    EXPECT_LT((r.trajectory.velocity(0.0) - v0).norm(), 1e-12);  // the trajectory starts from the true state
    // After the first primitive the speed is back within the limit.
    const double t1 = r.trajectory.pieces.front().duration;
    const Check c = check_trajectory(s, Trajectory{{r.trajectory.pieces.begin() + 1, r.trajectory.pieces.end()}, 0.0});
    EXPECT_LE(c.max_speed, lim.v_max * (1 + 1e-6));
    EXPECT_LE(r.trajectory.velocity(t1).norm(), lim.v_max * (1 + 1e-6));
  }
}

TEST(KinodynamicAstar, TieBreakerPullsTowardThePreviousTrajectory) {
  // An empty room: with a previous trajectory that bows north, the new search bends toward it.
  const Scenario s = room(false);
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  Trajectory previous;
  previous.pieces.push_back(constant_acceleration_piece({2, 2}, {0.6, 0.6}, {0.0, 0.0}, 10.0));  // to (8, 8)
  previous.pieces.push_back(constant_acceleration_piece({8, 8}, {0.6, 0.0}, {0.0, -0.0}, 10.0));  // to (14, 8)
  KinodynamicAstarParams p;
  p.w_tb = 0.0;
  const AstarResult plain = kinodynamic_astar(p, PlanningLimits{}, map, AstarQuery{{2, 2}, {0, 0}, {16, 2}});
  p.w_tb = 5.0;
  const AstarResult tied = kinodynamic_astar(p, PlanningLimits{}, map, AstarQuery{{2, 2}, {0, 0}, {16, 2}, &previous, 0.0});
  ASSERT_EQ(plain.status, AstarStatus::kReachedGoal);
  ASSERT_EQ(tied.status, AstarStatus::kReachedGoal);
  double plain_max_y = 0.0, tied_max_y = 0.0;
  for (double t = 0; t < plain.trajectory.duration(); t += 0.1) plain_max_y = std::max(plain_max_y, plain.trajectory.position(t).y());
  for (double t = 0; t < tied.trajectory.duration(); t += 0.1) tied_max_y = std::max(tied_max_y, tied.trajectory.position(t).y());
  EXPECT_GT(tied_max_y, plain_max_y + 1.0);
}

// Issue 17, paper-literal (12): each switch changes the search's cost, and the search still
// reaches the goal.
TEST(KinodynamicAstar, LiteralCostSwitchesChangeTheCost) {
  const MappingParams mp;
  const PlanningLimits lim;
  const Scenario s = random_scenario(3);
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, mp);
  const AstarQuery q{s.robot.start.head<2>(), Eigen::Vector2d::Zero(), s.goals[0].position};
  KinodynamicAstarParams ours;
  const AstarResult base = kinodynamic_astar(ours, lim, map, q);
  ASSERT_EQ(base.status, AstarStatus::kReachedGoal);
  KinodynamicAstarParams printed = ours;
  printed.cost_per_duration = false;
  KinodynamicAstarParams count = ours;
  count.obstacle_count = true;
  KinodynamicAstarParams heu = ours;
  heu.lambda_heu = 1.0;
  for (const KinodynamicAstarParams* p : {&printed, &count}) {
    const AstarResult r = kinodynamic_astar(*p, lim, map, q);
    ASSERT_EQ(r.status, AstarStatus::kReachedGoal);
    EXPECT_NE(r.cost, base.cost);
  }
  // Without obstacles m_o is 0 either way: the count switch changes nothing there.
  Scenario empty = s;
  empty.obstacles.clear();
  const GridPlanningMap open_map = GridPlanningMap::from_scenario(empty, {}, mp);
  const AstarResult e0 = kinodynamic_astar(ours, lim, open_map, q), e1 = kinodynamic_astar(count, lim, open_map, q);
  ASSERT_EQ(e0.status, AstarStatus::kReachedGoal);
  EXPECT_DOUBLE_EQ(e1.cost, e0.cost);
  // λ_heu = 1: a less greedy search expands more nodes.
  const AstarResult h = kinodynamic_astar(heu, lim, map, q);
  ASSERT_EQ(h.status, AstarStatus::kReachedGoal);
  EXPECT_GT(h.expansions, base.expansions);
}

}  // namespace
}  // namespace ptnav
