// Tests core/planning/planner.hpp: C4 on the two bridge scenarios, the bad-input statuses, the
// budget (with a deterministic fake clock), and the OMPL baselines through the facade.
#include "core/planning/planner.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "app/config/scenario_io.hpp"
#include "core/mapping/grid_planning_map.hpp"
#include "tests/core/planning/random_scenarios.hpp"

namespace ptnav {
namespace {

// A clock that advances `step` seconds every time it is read.
PlanBudget fake_budget(double seconds, double step) {
  auto t = std::make_shared<double>(0.0);
  return PlanBudget{seconds, [t, step] { return *t += step; }};
}

PlanRequest request(const Scenario& s) {
  PlanRequest r;
  r.start = s.robot.start.head<2>();
  r.goal = s.goals.at(0).position;
  return r;
}

TEST(Planner, C4ClimbsTheBridgeWhenItIsTheWayAndBypassesItWhenADetourIsCheaper) {
  const MappingParams mp;
  const PlannerParams pp;
  const Scenario bridge = app::load_scenario(app::resolve_scenario_path("bridge"));
  const Scenario detour = app::load_scenario(app::resolve_scenario_path("bridge-detour"));
  const GridPlanningMap bridge_map = GridPlanningMap::from_scenario(bridge, {}, mp);
  const GridPlanningMap detour_map = GridPlanningMap::from_scenario(detour, {}, mp);

  const PlanResult climb = plan(bridge_map, request(bridge), PlannerKind::kPtnav, pp, PlanBudget{});
  ASSERT_EQ(climb.status, PlanStatus::kSuccess) << climb.detail;
  // The search's own trajectory comes back too (for display), from the start to the goal.
  ASSERT_FALSE(climb.search_trajectory.empty());
  EXPECT_LT((climb.search_trajectory.position(0.0) - request(bridge).start).norm(), 1e-9);
  EXPECT_LT((climb.search_trajectory.position(climb.search_trajectory.duration()) - request(bridge).goal).norm(), 1e-6);
  EXPECT_TRUE(climb.stats.optimised);
  EXPECT_NE(climb.search_trajectory, climb.trajectory);
  // It crosses the wall's line on the plank (ground 0.3 m), up and down the ramps.
  bool on_plank = false;
  for (double t = 0.0; t < climb.trajectory.duration(); t += 0.05) {
    const Eigen::Vector2d p = climb.trajectory.position(t);
    if (std::abs(p.x()) < 0.1) {
      const Eigen::Vector2i c = bridge_map.elevation().cell_of(p);
      on_plank = bridge_map.elevation().ground(c.x(), c.y()) > 0.29;
      EXPECT_TRUE(on_plank) << "crossed x = 0 at y = " << p.y();
    }
  }
  EXPECT_TRUE(on_plank);

  const PlanResult bypass = plan(detour_map, request(detour), PlannerKind::kPtnav, pp, PlanBudget{});
  ASSERT_EQ(bypass.status, PlanStatus::kSuccess) << bypass.detail;
  double min_y_at_wall = 1e9;
  for (double t = 0.0; t < bypass.trajectory.duration(); t += 0.05) {
    const Eigen::Vector2d p = bypass.trajectory.position(t);
    if (std::abs(p.x()) < 0.1) min_y_at_wall = std::min(min_y_at_wall, p.y());
  }
  EXPECT_LT(min_y_at_wall, -3.8);  // through the opening south of the wall

  // Both costs (12) on the detour map: the climb (still a valid path there) against the bypass.
  const double climb_cost = path_cost(pp.astar, detour_map, climb.trajectory);
  const double bypass_cost = path_cost(pp.astar, detour_map, bypass.trajectory);
  ASSERT_EQ(first_collision_time(detour_map, climb.trajectory, 0.01), -1.0);
  std::printf("C4: bridge: climb cost %.1f (duration %.2f s); bridge-detour: bypass cost %.1f (duration %.2f s) "
              "vs climb cost %.1f there; w_te = %.0f, w_t = %.0f\n",
              path_cost(pp.astar, bridge_map, climb.trajectory), climb.trajectory.duration(), bypass_cost,
              bypass.trajectory.duration(), climb_cost, pp.astar.w_te, pp.astar.w_t);
  EXPECT_LT(bypass_cost, climb_cost);
  // For the record: the same two paths without the terrain term (w_te = 0).
  KinodynamicAstarParams no_terrain = pp.astar;
  no_terrain.w_te = 0.0;
  std::printf("C4 without the terrain term: climb %.1f, bypass %.1f\n", path_cost(no_terrain, detour_map, climb.trajectory),
              path_cost(no_terrain, detour_map, bypass.trajectory));
}

Scenario room() {
  Scenario s;
  s.name = "room";
  s.bounds.min = Eigen::Vector2d(0, 0);
  s.bounds.max = Eigen::Vector2d(20, 20);
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(10, 10, 0.5), Eigen::Vector3d(2, 2, 1), 0.0});
  for (const auto& [c, size] : std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
           {{15, 13}, {4.2, 0.2}}, {{15, 17}, {4.2, 0.2}}, {{13, 15}, {0.2, 4.2}}, {{17, 15}, {0.2, 4.2}}}) {
    s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(c.x(), c.y(), 0.5), Eigen::Vector3d(size.x(), size.y(), 1), 0.0});
  }
  return s;
}

TEST(Planner, BadInputsGetClearStatusesAndNoTrajectory) {
  const GridPlanningMap map = GridPlanningMap::from_scenario(room(), {}, MappingParams{});
  const PlannerParams pp;
  auto run = [&](Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d v = {0, 0}) {
    PlanRequest r;
    r.start = a;
    r.goal = b;
    r.start_velocity = v;
    return plan(map, r, PlannerKind::kPtnav, pp, fake_budget(1.0, 1e-4));
  };
  struct Case {
    PlanResult result;
    PlanStatus expected;
    const char* words;
  };
  const Case cases[] = {
      {run({2, 2}, {10, 10}), PlanStatus::kGoalInCollision, "goal (10.000000, 10.000000) is in collision"},
      {run({10.2, 9.8}, {2, 2}), PlanStatus::kStartInCollision, "start (10.200000, 9.800000) is in collision"},
      {run({2, 2}, {25, 3}), PlanStatus::kGoalOutOfBounds, "outside the map bounds"},
      {run({-1, 2}, {3, 3}), PlanStatus::kStartOutOfBounds, "outside the map bounds"},
      {run({2, 2}, {15, 15}), PlanStatus::kUnreachable, "unreachable"},
      {run({2, 2}, {18, 2}, {1.2, 0.0}), PlanStatus::kStartTooFast, "exceeds v_max"},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(c.result.status, c.expected) << c.result.detail;
    EXPECT_NE(c.result.detail.find(c.words), std::string::npos) << c.result.detail;
    EXPECT_TRUE(c.result.trajectory.empty());
  }
  // Unreachable is decided before any search.
  EXPECT_EQ(cases[4].result.stats.expansions, 0);
  // A start 8 % too fast is planned from, not refused.
  const PlanResult fast = run({2, 2}, {18, 2}, {1.08, 0.0});
  EXPECT_EQ(fast.status, PlanStatus::kSuccess) << fast.detail;
  EXPECT_THROW(planner_kind_from_string("astar"), std::invalid_argument);
}

TEST(Planner, NeverRunsPastTheBudget) {
  // A hard query (long detour around a wall with a narrow slit) and a budget the search cannot meet.
  Scenario s = room();
  s.obstacles.emplace_back(BoxObstacle{Eigen::Vector3d(5, 10, 0.5), Eigen::Vector3d(0.2, 17.0, 1), 0.0});
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  PlannerParams pp;
  pp.astar.lambda_heu = 1.0;
  PlanRequest r;
  r.start = Eigen::Vector2d(2, 2);
  r.goal = Eigen::Vector2d(8, 2);
  for (const PlannerKind kind : {PlannerKind::kPtnav, PlannerKind::kRrtStar, PlannerKind::kBitStar, PlannerKind::kSst}) {
    auto calls = std::make_shared<int>(0);
    // Each clock read advances 1 ms; a 20 ms budget allows about 20 polls.
    PlanBudget budget{0.02, [calls] { return 1e-3 * ++*calls; }};
    const PlanResult res = plan(map, r, kind, pp, budget);
    EXPECT_LE(res.stats.search_time_s, 0.02 + 2e-3) << to_string(kind);
    EXPECT_LT(*calls, 200) << to_string(kind);
    if (res.status != PlanStatus::kSuccess) {
      EXPECT_EQ(res.status, PlanStatus::kBudgetExhausted) << to_string(kind) << ": " << res.detail;
    }
  }
}

TEST(Planner, OmplBaselinesSucceedOnARandomMapWithinTheLimits) {
  const Scenario s = testing::random_scenario(3);
  const MappingParams mp;
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, mp);
  const PlannerParams pp;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const PlannerKind kind : {PlannerKind::kRrtStar, PlannerKind::kBitStar, PlannerKind::kSst}) {
    // Real clock, 0.3 s (SST 2 s: its first solution takes ~0.25 s median, 1.5 s max, core/DESIGN.md D16): OMPL's per-iteration cost grows with its tree, so a fake clock advanced
    // per read would not bound its work. (Success, not speed, is asserted here.)
    const auto t0 = std::chrono::steady_clock::now();
    const PlanBudget budget{kind == PlannerKind::kSst ? 2.0 : 0.3, [t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }};
    const PlanResult res = plan(map, request(s), kind, pp, budget);
    ASSERT_EQ(res.status, PlanStatus::kSuccess) << to_string(kind) << ": " << res.detail;
    EXPECT_TRUE(res.search_trajectory.empty());  // ptnav only
    const double T = res.trajectory.duration();
    double vmax = 0, amax = 0, clear = 1e9;
    for (double t = 0.0; t <= T; t += 0.01) {
      vmax = std::max(vmax, res.trajectory.velocity(t).norm());
      amax = std::max(amax, res.trajectory.acceleration(t).norm());
      clear = std::min(clear, testing::min_footprint_distance(s, res.trajectory.position(t)));
    }
    EXPECT_LE(vmax, pp.limits.v_max * (1 + 1e-6)) << to_string(kind);
    EXPECT_LE(amax, pp.limits.a_max * (1 + 1e-6)) << to_string(kind);
    EXPECT_GE(clear, mp.robot_radius + mp.safety_margin) << to_string(kind);
    const double end_error = (res.trajectory.position(T) - s.goals[0].position).norm();
    EXPECT_LE(end_error, kind == PlannerKind::kSst ? pp.ompl.goal_radius : 1e-6) << to_string(kind);
  }
}

// This thread's CPU time [s]: a budget clock that other processes' load cannot advance, so the
// budget tests below check the planners' own polling, not the machine's scheduling.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

TEST(Planner, OmplRunsAreRepeatableFromTheSeed) {
  // A clock advanced per read makes the number of OMPL iterations a pure function of the inputs;
  // the seed then fixes every random draw.
  const Scenario s = testing::random_scenario(3);
  const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  for (const PlannerKind kind : {PlannerKind::kRrtStar, PlannerKind::kBitStar, PlannerKind::kSst}) {
    auto run = [&](int seed) {
      PlannerParams pp;
      pp.ompl.seed = seed;
      // ~1000 (RRT*), 5000 (BIT*), 50000 (SST) termination checks: each finds a solution.
      const double seconds = kind == PlannerKind::kRrtStar ? 0.1 : kind == PlannerKind::kBitStar ? 0.5 : 5.0;
      return plan(map, request(s), kind, pp, fake_budget(seconds, 1e-4));
    };
    const PlanResult a = run(7), b = run(7), c = run(8);
    ASSERT_EQ(a.status, PlanStatus::kSuccess) << to_string(kind) << ": " << a.detail;
    ASSERT_EQ(b.status, PlanStatus::kSuccess) << to_string(kind) << ": " << b.detail;
    EXPECT_EQ(a.trajectory, b.trajectory) << to_string(kind);
    EXPECT_EQ(a.detail, b.detail) << to_string(kind);
    if (c.status == PlanStatus::kSuccess) {
      EXPECT_NE(a.trajectory, c.trajectory) << to_string(kind) << ": another seed, another sample sequence";
    }
  }
}

TEST(Planner, OmplPlannersEndWithinTheBudget) {
  // The planner's own elapsed time (PlanStats::search_time_s: solve, simplification and time
  // parameterisation) on this thread's CPU clock stays within 1.2 budget + 50 ms.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const PlannerParams pp;
  double worst = 0.0;
  for (const std::uint64_t seed : {3u, 11u}) {
    const Scenario s = testing::random_scenario(seed);
    const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
    for (const PlannerKind kind : {PlannerKind::kRrtStar, PlannerKind::kBitStar, PlannerKind::kSst}) {
      for (const double budget : {0.02, 0.15}) {
        const PlanResult r = plan(map, request(s), kind, pp, PlanBudget{budget, thread_cpu_seconds});
        EXPECT_LE(r.stats.search_time_s, 1.2 * budget + 0.05) << to_string(kind) << " seed " << seed << ": " << r.detail;
        EXPECT_TRUE(r.status == PlanStatus::kSuccess || r.status == PlanStatus::kBudgetExhausted)
            << to_string(kind) << ": " << to_string(r.status) << " " << r.detail;
        worst = std::max(worst, r.stats.search_time_s - budget);
      }
    }
  }
  std::printf("OMPL budget: worst overrun %.1f ms (CPU time)\n", 1e3 * worst);
}

TEST(Planner, PtnavOnRandomClutteredMapsSucceedsCollisionFreeWithinLimits) {
  // The full pipeline (search + optimisation) over 200 seeded maps with an independently checked
  // path (flood fill at the planner's effective inflation + 0.1 m, as in kinodynamic_astar_test).
  const MappingParams mp;
  const PlannerParams pp;
  const double required = mp.robot_radius + mp.safety_margin;
  const double exist_radius = required + mp.resolution * (std::sqrt(2.0) + 0.45) + 0.1;
  const double tol = 1.0 + pp.optimizer.limit_tolerance;
  int maps = 0, solved = 0, optimised = 0;
  double worst_clear = 1e9, worst_v = 0, worst_a = 0, worst_j = 0, sum_T = 0;
  for (std::uint64_t seed = 1; maps < 200; ++seed) {
    const Scenario s = testing::random_scenario(seed);
    if (!testing::path_exists(s, s.robot.start.head<2>(), s.goals[0].position, exist_radius, 0.1)) continue;
    ++maps;
    const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, mp);
    const PlanResult r = plan(map, request(s), PlannerKind::kPtnav, pp, PlanBudget{});
    if (r.status != PlanStatus::kSuccess) {
      ADD_FAILURE() << "seed " << seed << ": " << to_string(r.status) << " " << r.detail;
      continue;
    }
    ++solved;
    optimised += r.stats.optimised;
    const Trajectory& traj = r.trajectory;
    double clear = 1e9, v = 0, a = 0, j = 0;
    for (double t = 0.0; t <= traj.duration() + 1e-12; t += 0.01) {
      clear = std::min(clear, testing::min_footprint_distance(s, traj.position(t)));
      v = std::max(v, traj.velocity(t).norm());
      a = std::max(a, traj.acceleration(t).norm());
      j = std::max(j, traj.jerk(t).norm());
    }
    EXPECT_GE(clear, required) << "seed " << seed;
    EXPECT_LE(v, pp.limits.v_max * tol) << "seed " << seed;
    EXPECT_LE(a, pp.limits.a_max * tol) << "seed " << seed;
    if (r.stats.optimised) {
      EXPECT_LE(j, pp.limits.j_max * tol) << "seed " << seed;
      worst_j = std::max(worst_j, j);
    }
    EXPECT_LT((traj.position(traj.duration()) - s.goals[0].position).norm(), 1e-6) << "seed " << seed;
    worst_clear = std::min(worst_clear, clear);
    worst_v = std::max(worst_v, v);
    worst_a = std::max(worst_a, a);
    sum_T += traj.duration();
  }
  std::printf("ptnav: %d/%d maps solved, %d optimised (the rest keep the A* trajectory), mean duration %.2f s, "
              "worst clearance %.3f m (required %.2f), max |v| %.3f, |a| %.3f, |j| (optimised) %.3f (limits %.1f/%.1f/%.1f, tolerance %.0f %%)\n",
              solved, maps, optimised, sum_T / std::max(1, solved), worst_clear, required, worst_v, worst_a, worst_j,
              pp.limits.v_max, pp.limits.a_max, pp.limits.j_max, 100.0 * pp.optimizer.limit_tolerance);
  EXPECT_GE(solved, 198);  // >= 99 %
}

}  // namespace
}  // namespace ptnav
