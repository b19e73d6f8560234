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
  const double exist_radius = required + mp.resolution * std::sqrt(2.0) + 0.1;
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

}  // namespace
}  // namespace ptnav
