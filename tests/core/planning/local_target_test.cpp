// Tests core/planning/local_target.hpp: the local target and T rule (the PT law's peak command
// stays within v_max, the trajectory's timing is kept when slower), and each replanning reason.
#include "core/planning/local_target.hpp"

#include <gtest/gtest.h>

#include "core/mapping/grid_planning_map.hpp"

namespace ptnav {
namespace {

Trajectory straight(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed) {
  const Eigen::Vector2d d = to - from;
  Trajectory t;
  t.pieces.push_back(constant_acceleration_piece(from, speed * d.normalized(), Eigen::Vector2d::Zero(), d.norm() / speed));
  return t;
}

Scenario open_room(bool with_box) {
  Scenario s;
  s.name = "t";
  s.bounds.min = Eigen::Vector2d(0, 0);
  s.bounds.max = Eigen::Vector2d(20, 10);
  if (with_box) s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(12, 5, 0.5), Eigen::Vector3d(1, 1, 1), 0.0});
  return s;
}

TEST(LocalTarget, TargetOnTheTrajectoryAndAFeasiblePrescribedTime) {
  const LocalTargetParams p;
  const PlanningLimits lim;
  const double k_r = 0.01;
  const int m = 1;
  const Trajectory traj = straight({1, 5}, {19, 5}, 0.8);
  // Robot on the trajectory at t = 3 s: target 2 s ahead, 1.6 m away; T from the speed bound.
  const LocalTarget a = choose_local_target(p, lim, k_r, m, traj, 3.0, traj.position(3.0));
  ASSERT_TRUE(a.feasible);
  EXPECT_NEAR(a.trajectory_time, 5.0, 1e-12);
  EXPECT_LT((a.position - traj.position(5.0)).norm(), 1e-12);
  EXPECT_FALSE(a.is_goal);
  const double r0 = (a.position - traj.position(3.0)).norm();
  EXPECT_NEAR(a.T, (1 + m) * r0 / (lim.v_max - k_r * r0), 1e-12);  // 2·1.6/0.984 = 3.25 s > 2 s
  EXPECT_LE((k_r + (1.0 + m) / a.T) * r0, lim.v_max + 1e-12);     // the law's peak command (§5)
  // A slow trajectory keeps its own timing.
  const Trajectory slow = straight({1, 5}, {19, 5}, 0.1);
  const LocalTarget b = choose_local_target(p, lim, k_r, m, slow, 0.0, slow.position(0.0));
  EXPECT_NEAR(b.T, 2.0, 1e-12);
  // Near the end the target is the goal, and T never drops below min_time.
  const LocalTarget c = choose_local_target(p, lim, k_r, m, traj, traj.duration() - 0.1, traj.position(traj.duration()));
  EXPECT_TRUE(c.is_goal);
  EXPECT_GE(c.T, p.min_time);
  // Property over many states: the initial command never exceeds v_max.
  for (double t = 0.0; t < traj.duration(); t += 0.37) {
    for (const double off : {0.0, 0.5, -1.0}) {
      const Eigen::Vector2d robot = traj.position(t) + Eigen::Vector2d(0.0, off);
      const LocalTarget d = choose_local_target(p, lim, k_r, m, traj, t, robot);
      ASSERT_TRUE(d.feasible);
      const double r = (d.position - robot).norm();
      EXPECT_LE((k_r + (1.0 + m) / d.T) * r, lim.v_max * (1 + 1e-12));
    }
  }
  // Infeasible: k_r·r0 >= v_max.
  EXPECT_LT(feasible_prescribed_time(200.0, 1.0, 0.01, 1, 0.5), 0.0);
  EXPECT_FALSE(choose_local_target(p, lim, k_r, m, Trajectory{}, 0.0, {0, 0}).feasible);
}

TEST(LocalTarget, ReplanOnlyWhenThePlanTurnsInfeasibleOrTheRobotIsTooClose) {
  const LocalTargetParams p;
  const MappingParams mp;
  const GridPlanningMap empty = GridPlanningMap::from_scenario(open_room(false), {}, mp);
  const GridPlanningMap boxed = GridPlanningMap::from_scenario(open_room(true), {}, mp);
  const Trajectory traj = straight({1, 5}, {19, 5}, 1.0);
  const Eigen::Vector2d goal(19, 5);
  EXPECT_EQ(should_replan(p, empty, traj, 2.0, traj.position(2.0), goal), ReplanReason::kNone);
  EXPECT_EQ(should_replan(p, empty, Trajectory{}, 0.0, {1, 5}, goal), ReplanReason::kNoPlan);
  EXPECT_EQ(should_replan(p, empty, traj, 2.0, traj.position(2.0), {19, 6}), ReplanReason::kGoalChanged);
  // A new box on the path 8 m ahead: within the 6 s horizon only once the robot is close enough.
  EXPECT_EQ(should_replan(p, boxed, traj, 2.0, traj.position(2.0), goal), ReplanReason::kNone);
  EXPECT_EQ(should_replan(p, boxed, traj, 6.0, traj.position(6.0), goal), ReplanReason::kPlanBlocked);
  // Off the path, next to the box: too close.
  EXPECT_EQ(should_replan(p, boxed, straight({1, 8}, {19, 8}, 1.0), 11.0, {12.0, 5.8}, {19, 8}), ReplanReason::kTooClose);
  EXPECT_EQ(should_replan(p, empty, traj, 2.0, traj.position(2.0) + Eigen::Vector2d(0, 0.5), goal), ReplanReason::kDeviated);
  EXPECT_STREQ(to_string(ReplanReason::kPlanBlocked), "plan_blocked");
}

}  // namespace
}  // namespace ptnav
