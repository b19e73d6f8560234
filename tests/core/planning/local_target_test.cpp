// Tests core/planning/local_target.hpp: the local target and T rule (the PT law's peak command
// stays within v_max, the trajectory's timing is kept when slower), and each replanning reason.
#include "core/planning/local_target.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/control/reactive_controller.hpp"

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
  EXPECT_LE((k_r + (1.0 + m) / a.T) * r0, lim.v_max + 1e-12);     // the law's peak command (core/DESIGN.md D3)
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

// Issue 17 item 4: with T from body_prescribed_time, the law's first command (a real controller
// tick at t0) stays within every body-frame limit, for random targets and headings, with and
// without a margin, and T never drops below the isotropic rule's T.
TEST(LocalTarget, BodyPrescribedTimeKeepsTheFirstCommandWithinEveryLimit) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ReactiveParams rp;
  rp.limits = VelocityLimits{true, 1.0, 0.4, 1.0};
  for (int k = 0; k < 400; ++k) {
    const Pose2 pose{-3.0 + 6.0 * u(rng), -3.0 + 6.0 * u(rng), M_PI * (2.0 * u(rng) - 1.0)};
    const double r0 = 0.1 + 2.9 * u(rng), bearing = M_PI * (2.0 * u(rng) - 1.0);
    const Eigen::Vector2d target(pose.x + r0 * std::cos(bearing), pose.y + r0 * std::sin(bearing));
    const double margin = k % 2 == 0 ? 1.0 : 0.8;
    const double t_iso = feasible_prescribed_time(r0, rp.limits.vx_max, rp.pt.k_r, rp.pt.m, 0.5);
    ASSERT_GT(t_iso, 0.0);
    const double T = body_prescribed_time(rp, margin, pose, target, t_iso);
    ASSERT_GE(T, t_iso);
    ReactiveState st;
    set_reactive_target(target, 0.0, T, &st);
    const ReactiveOutput o = step_reactive(rp, pose, 0.0, &st);
    const double tol = 1e-9;
    EXPECT_LE(std::abs(o.twist.v_x), margin * rp.limits.vx_max + tol) << k;
    EXPECT_LE(std::abs(o.twist.v_y), margin * rp.limits.vy_max + tol) << k;
    EXPECT_LE(std::abs(o.twist.omega), margin * rp.limits.wz_max + tol) << k;
    EXPECT_FALSE(o.saturated) << k << " r0 " << r0 << " delta " << o.polar.delta << " T " << T;
  }
}

}  // namespace
}  // namespace ptnav
