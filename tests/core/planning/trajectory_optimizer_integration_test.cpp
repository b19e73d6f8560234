// Tests core/planning/trajectory_optimizer.hpp with the real pipeline: the kinodynamic A* on the
// grid planning map of seeded random scenarios gives the guess (integration: seconds, not in the
// ASan subset).
#include <algorithm>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "core/mapping/grid_planning_map.hpp"
#include "core/planning/kinodynamic_astar.hpp"
#include "core/planning/trajectory_optimizer.hpp"
#include "tests/core/planning/random_scenarios.hpp"

namespace ptnav {
namespace {

std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// The pipeline the planner runs: kinodynamic A* on the grid map of a seeded random cluttered
// scenario, its path as the guess, the optimiser with the A*'s limits. The result must keep the
// exact clearance robot_radius + safety_margin from the scenario geometry (sampled at 0.01 s),
// stay within the limits (5 %) and take less time than the A* path.
TEST(OptimizeTrajectory, RefinesKinodynamicAstarPathsOnRandomGridMaps) {
  const MappingParams mp;
  const KinodynamicAstarParams ap;
  const PlanningLimits lim;
  TrajectoryOptimizerParams p;
  p.max_vel = lim.v_max;
  p.max_acc = lim.a_max;
  p.max_jerk = lim.j_max;
  const double required = mp.robot_radius + mp.safety_margin;
  int maps = 0;
  double worst_clearance = 1e9, sum_ratio = 0.0;
  for (std::uint64_t seed = 1; maps < 6 && seed < 40; ++seed) {
    const Scenario s = testing::random_scenario(seed);
    const Eigen::Vector2d a = s.robot.start.head<2>(), b = s.goals[0].position;
    const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, mp);
    const AstarResult search = kinodynamic_astar(ap, lim, map, AstarQuery{a, Eigen::Vector2d::Zero(), b});
    if (search.status != AstarStatus::kReachedGoal) continue;
    ++maps;
    OptimizerInput in = make_optimizer_input(search.trajectory, 0.75);
    in.tail.rightCols<2>().setZero();  // stop at the goal
    const OptimizeResult r = optimize_trajectory(p, map, in);
    EXPECT_EQ(r.status, OptimizeStatus::kSuccess) << "seed " << seed << ": " << r.detail;
    if (r.status != OptimizeStatus::kSuccess) continue;
    const Trajectory& t = r.trajectory;
    for (double time = 0.0; time <= t.duration(); time += 0.01) {
      const double d = testing::min_footprint_distance(s, t.position(time));
      worst_clearance = std::min(worst_clearance, d);
      EXPECT_GE(d, required) << "seed " << seed << " t = " << time;
      if (d < required) break;
    }
    EXPECT_LE(r.check.max_vel, 1.05 * lim.v_max) << "seed " << seed;
    EXPECT_LE(r.check.max_acc, 1.05 * lim.a_max) << "seed " << seed;
    EXPECT_LE(r.check.max_jerk, 1.05 * lim.j_max) << "seed " << seed;
    EXPECT_LT(t.duration(), search.trajectory.duration()) << "seed " << seed;
    EXPECT_LT((t.position(t.duration()) - b).norm(), 1e-6);
    sum_ratio += t.duration() / search.trajectory.duration();
  }
  EXPECT_EQ(maps, 6);
  RecordProperty("worst_exact_clearance_m", fmt_g(worst_clearance));
  RecordProperty("mean_duration_ratio_to_astar", fmt_g(sum_ratio / std::max(1, maps)));
}

}  // namespace
}  // namespace ptnav
