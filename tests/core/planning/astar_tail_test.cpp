// Tests the tail-latency measures of core/planning/kinodynamic_astar.hpp (issue 14): the goal
// distance field (geodesic distance around obstacles, reachability as grid_reachable), and that
// the geodesic heuristic keeps the search out of a dead end that the straight-line one explores,
// with the same success on random maps.
#include "core/planning/kinodynamic_astar.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <random>
#include <vector>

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
  on.geodesic_heuristic = true;  // an option, off by default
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

namespace ptnav {
namespace {

// Not a check: prints the tail figures of the core/DESIGN.md D17 disc maps (planner_bench's set: 20 x 20 m, 60
// discs r 0.3-1.0 m, start (1, 1), goal (19, 19), seeds 1000-1019) on this thread's CPU clock,
// before (no geodesic heuristic, no warm start) and after, one cold plan per map plus replans
// every 1 s along it. planner_bench (BM_Plan, BM_Replan) is the benchmark; this runs without the app.
// Run: astar_tail_test --gtest_also_run_disabled_tests --gtest_filter=*TailFigures*
TEST(PlannerTail, DISABLED_TailFiguresOnTheDiscMaps) {
  auto cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  auto q = [](std::vector<double> v, double f) {
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(std::ceil(f * static_cast<double>(v.size())));
    return v.empty() ? 0.0 : v[std::clamp<std::size_t>(k, 1, v.size()) - 1];
  };
  for (int variant = 0; variant < 3; ++variant) {
    PlannerParams pp;  // 0 before, 1 the defaults after (geodesic heuristic), 2 also warm_start
    pp.astar.geodesic_heuristic = variant >= 1;
    pp.warm_start = variant == 2;
    std::vector<double> first, first_search, first_opt, re, re_search, re_opt, dur, clear;
    int maps = 0, solved = 0, replans = 0, re_ok = 0, warm = 0;
    for (std::uint64_t seed = 1000; seed < 1020; ++seed) {
      Scenario s;
      s.bounds.min = Eigen::Vector2d(0, 0);
      s.bounds.max = Eigen::Vector2d(20, 20);
      std::mt19937_64 rng(seed);
      std::uniform_real_distribution<double> pos(0.0, 20.0), rad(0.3, 1.0);
      while (s.obstacles.size() < 60) {
        const Eigen::Vector2d c(pos(rng), pos(rng));
        const double r = rad(rng);
        if ((c - Eigen::Vector2d(1, 1)).norm() < r + 1.0 || (c - Eigen::Vector2d(19, 19)).norm() < r + 1.0) continue;
        s.obstacles.emplace_back(CylinderObstacle{c, r, 1.5});
      }
      const GridPlanningMap map = GridPlanningMap::from_scenario(s, {}, MappingParams{});
      if (!grid_reachable(map, {1, 1}, {19, 19})) continue;
      ++maps;
      PlanRequest req;
      req.start = {1, 1};
      req.goal = {19, 19};
      PlanBudget b{1.0, cpu, true, cpu};  // the CPU clock also splits search and optimisation
      const double c0 = cpu();
      const PlanResult r = plan(map, req, PlannerKind::kPtnav, pp, b);
      first.push_back(1e3 * (cpu() - c0));
      if (r.status != PlanStatus::kSuccess) continue;
      ++solved;
      first_search.push_back(1e3 * r.stats.search_cpu_s);
      first_opt.push_back(1e3 * r.stats.optimisation_cpu_s);
      dur.push_back(r.trajectory.duration());
      double cl = 1e9;
      for (double t = 0; t <= r.trajectory.duration(); t += 0.01) cl = std::min(cl, map.clearance(r.trajectory.position(t)));
      clear.push_back(cl);
      Trajectory cur = r.trajectory;
      std::mt19937_64 noise(77);
      std::uniform_real_distribution<double> unit(-1.0, 1.0);
      for (int k = 0; k < 40 && cur.duration() > 3.1; ++k) {
        const double ts = 1.1;
        PlanRequest rq;
        rq.start = cur.position(ts) + Eigen::Vector2d(0.15 * unit(noise), 0.15 * unit(noise));
        if (map.in_collision(rq.start)) rq.start = cur.position(ts);
        rq.start_velocity = cur.velocity(ts);
        rq.start_acceleration = cur.acceleration(ts);
        rq.goal = {19, 19};
        rq.previous = &cur;
        rq.previous_time = ts;
        ++replans;
        const double c1 = cpu();
        PlanResult rr = plan(map, rq, PlannerKind::kPtnav, pp, b);
        const double ms = 1e3 * (cpu() - c1);
        if (rr.status != PlanStatus::kSuccess) break;
        ++re_ok;
        warm += rr.stats.warm_started;
        re.push_back(ms);
        re_search.push_back(1e3 * rr.stats.search_cpu_s);
        re_opt.push_back(1e3 * rr.stats.optimisation_cpu_s);
        cur = std::move(rr.trajectory);
      }
    }
    std::printf("%s: first plans %d/%d solved, CPU ms p50/p95/max total %.2f/%.2f/%.2f search %.2f/%.2f/%.2f opt "
                "%.2f/%.2f/%.2f; duration median %.2f s, clearance median %.3f min %.3f m\n",
                variant == 0 ? "before" : variant == 1 ? "after " : "after+warm", solved, maps, q(first, 0.5), q(first, 0.95), q(first, 1.0),
                q(first_search, 0.5), q(first_search, 0.95), q(first_search, 1.0), q(first_opt, 0.5), q(first_opt, 0.95),
                q(first_opt, 1.0), q(dur, 0.5), q(clear, 0.5), q(clear, 0.0001));
    std::printf("%s: replans %d/%d ok (%d warm), CPU ms p50/p95/max total %.2f/%.2f/%.2f search %.2f/%.2f/%.2f opt "
                "%.2f/%.2f/%.2f\n",
                variant == 0 ? "before" : variant == 1 ? "after " : "after+warm", re_ok, replans, warm, q(re, 0.5), q(re, 0.95), q(re, 1.0), q(re_search, 0.5),
                q(re_search, 0.95), q(re_search, 1.0), q(re_opt, 0.5), q(re_opt, 0.95), q(re_opt, 1.0));
  }
}

}  // namespace
}  // namespace ptnav
