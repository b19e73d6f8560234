// Tests app/cli/nav_session.hpp end to end (label integration): `ptnav run` of the five experiments
// with the sensed map on the simulated A1, headless and --fast; and the fault paths.
// Each run's wall time is printed (the suite's timing lives in the report, not in assertions).
#include "app/cli/nav_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"
#include "tests/json_schema.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

RunOutput run(const std::string& scenario, const std::string& map = "sensed", const std::string& controller = "ptc",
              double timeout_s = 300.0, double fault_after = -1.0, const std::vector<std::string>& sets = {}) {
  RunRequest r;
  r.scenario = scenario;
  r.fast = true;
  r.headless = true;
  r.map = map;
  r.controller = controller;
  r.timeout_s = timeout_s;
  r.planner_fault_after_s = fault_after;
  AppConfig config = load_app_config(default_config_path());
  for (const std::string& kv : sets) apply_override(&config, kv);
  RunOutput out = run_navigation(r, config);
  std::printf("[ run ] %s (%s map, %s): %s, sim %.1f s, wall %.1f s, replans %lld, collisions %lld, falls %lld, "
              "arrival |e| mean %.3f s max %.3f s\n",
              scenario.c_str(), map.c_str(), controller.c_str(), to_string(out.result.outcome).c_str(),
              out.result.sim_time, out.result.wall_time, static_cast<long long>(out.result.replans),
              static_cast<long long>(out.result.collisions), static_cast<long long>(out.result.falls),
              out.result.arrival.abs_error.mean(),
              out.result.arrival.abs_error.count ? out.result.arrival.abs_error.max : 0.0);
  for (const std::string& e : out.result.events) std::printf("        %s\n", e.c_str());
  // Every report is in the documented format.
  EXPECT_EQ(testing::schema_report(testing::load_schema("app/nav/run_report.schema.json"), out.report), "") << scenario;
  return out;
}

// A successful run may pass through transient planning failures (a kick pushes the robot into an
// obstacle's safety zone, a sweep reveals a wall across the plan): they are warnings in the log,
// and the run must still end with every goal reached. Only the tests that were seen to log them
// (BridgeCrossesFromSeveralStarts, the fault tests) allow warnings; the others must log none.
void expect_success(const RunOutput& out) {
  EXPECT_EQ(out.result.outcome, RunOutcome::kAllGoalsReached) << out.result.reason;
  for (std::size_t i = 0; i < out.result.goals.size(); ++i) EXPECT_TRUE(out.result.goals[i].reached) << "goal " << i + 1;
  EXPECT_EQ(out.result.collisions, 0);
  EXPECT_EQ(out.result.falls, 0);
  EXPECT_EQ(out.result.nan_commands, 0);
  EXPECT_EQ(out.exit_code, kExitOk);
  EXPECT_GT(out.result.arrival.arrived, 0);  // local targets were reached, so the error is measured
}

// Writes a variant of a built-in scenario to a temp file and returns its path.
std::string variant(const std::string& base, const std::function<void(Scenario*)>& edit, const std::string& name) {
  Scenario s = load_scenario(resolve_scenario_path(base));
  edit(&s);
  s.name = name;
  const std::string path = (std::filesystem::temp_directory_path() / ("ptnav_" + name + ".yaml")).string();
  save_scenario(s, path);
  return path;
}

TEST(NavSession, Indoor) {
  expect_success(run("indoor"));
}

TEST(NavSession, DisturbancesRecovered) {
  testing::AllowLogWarnings allow;  // a kick can leave the robot where one planning cycle finds no path (measured: 1 warning)
  const RunOutput out = run("disturbances");
  expect_success(out);
  EXPECT_EQ(out.result.disturbances, 5);
  EXPECT_TRUE(out.result.recovered);
}

// On the plank: inside its footprint (x in [-1.5, 1.5], |y| <= 0.175) with the trunk raised by it.
bool on_plank(const Eigen::Vector3d& p) { return std::abs(p.x()) < 1.4 && std::abs(p.y()) < 0.25 && p.z() > 0.45; }
// Through the detour: in the wall's x range, south of its opening's edge (y < -3.8).
bool on_detour(const Eigen::Vector3d& p) { return std::abs(p.x()) < 1.4 && p.y() < -3.8; }
// How many of the run's trajectory samples satisfy `where`.
int samples_where(const RunOutput& out, bool (*where)(const Eigen::Vector3d&)) {
  int n = 0;
  for (const auto& p : out.result.trajectory) n += where(p.p_W) ? 1 : 0;
  return n;
}

// Sensed map: every feasible path crosses the 0.35 m plank. Needs the live traversability rules of
// core/mapping (unseen cells make no steps, neighbour-difference steps, shadow edges near the robot)
// and the narrow-terrain target rule with heading hold (app/nav/planner_adapter.cpp).
TEST(NavSession, BridgeCrossesThePlank) {
  // One planning cycle may fail on the sensed map and the next succeed (2026-12-25: "open set
  // empty" once at 32.9 s at the ramp's foot, logged as a warning); more than two is a regression.
  testing::AllowLogWarnings allow;
  const RunOutput out = run("bridge");
  expect_success(out);
  EXPECT_LE(out.report.at("plan_failures").get<int>(), 2);
  EXPECT_GT(samples_where(out, on_plank), 10) << "the robot never walked along the plank";
}

// The crossing must not depend on how the robot meets the ramp: start poses that reach it straight,
// diagonally near its low end, and from either side of the hall (the last three used to fall at the
// ramp top or the plank end).
TEST(NavSession, BridgeCrossesFromSeveralStarts) {
  // Some starts pass through transient planning failures near the ramps (4 warnings measured).
  testing::AllowLogWarnings allow;
  const std::vector<Eigen::Vector3d> starts = {
      {-7.0, 0.0, 0.3}, {-5.0, -4.0, 0.3}, {-6.0, -2.0, 0.3}, {-6.0, 2.0, 0.3}, {-6.5, 3.5, 0.3}};
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Eigen::Vector3d st = starts[i];
    SCOPED_TRACE("start (" + std::to_string(st.x()) + ", " + std::to_string(st.y()) + ", " + std::to_string(st.z()) + ")");
    const std::string path = variant("bridge", [&](Scenario* s) { s->robot.start = st; }, "bridge-start-" + std::to_string(i));
    const RunOutput out = run(path);
    expect_success(out);
    EXPECT_GT(samples_where(out, on_plank), 10) << "the robot never walked along the plank";
  }
}

// A start from which the sensed map shows the bridge cut off (side-face returns at the ramp's top
// read as a step; the far ramp is shadowed by the plank's end for a LiDAR on the floor): the robot
// heads for the reachable point nearest to the goal (planner.partial_plans) and, once on the ramp,
// sees the way on and crosses. Without it the run ended in a planner fault at 4.7 s, the robot
// standing where the map could not change (one of 5 such starts in 40 random ones of
// tests/bench/bridge_random_starts.py, 2026-12-25).
TEST(NavSession, BridgeThatLooksCutOffFromTheStartIsCrossed) {
  testing::AllowLogWarnings allow;
  const std::string path =
      variant("bridge", [](Scenario* s) { s->robot.start = {-5.89, -2.1, -3.01}; }, "bridge-cut-off");
  const RunOutput out = run(path);
  expect_success(out);
  EXPECT_GT(samples_where(out, on_plank), 10) << "the robot never walked along the plank";
  int partial = 0, again = 0;
  for (const std::string& e : out.result.events) {
    partial += e.find("goal cut off on the sensed map") != std::string::npos;
    again += e.find("the goal is reachable again") != std::string::npos;
  }
  EXPECT_GT(partial, 0) << "no plan went for the nearest reachable point: the test no longer covers the case";
  EXPECT_GT(again, 0) << "no plan for the goal itself once the map opened";
  const RunOutput without = run(path, "sensed", "ptc", 300.0, -1.0, {"planner.partial_plans=false"});
  EXPECT_EQ(without.result.outcome, RunOutcome::kPlannerFault) << "without partial plans it should fail as it did";
}

// Issue 17: the paper's law (6)/(7) itself on the bridge (no heading hold): the narrow-terrain rule
// only chooses targets (the line-up, then steered ones) and T; the report says so. From the
// scenario's own start it crosses (as from 7 of 13 starts of tests/bench/bridge_starts.sh, 2026-12-25).
TEST(NavSession, BridgeCrossesWithTheLawUnmodified) {
  // One planning cycle may fail on the way and the next succeed (2026-12-22: "open set empty" once
  // at 29.3 s, 1 of the 5 allowed in a row, logged as a warning); more than two is a regression.
  testing::AllowLogWarnings allow;
  const RunOutput out = run("bridge", "sensed", "ptc", 300.0, -1.0, {"narrow_terrain.heading_hold=false"});
  expect_success(out);
  EXPECT_LE(out.report.at("plan_failures").get<int>(), 2);
  EXPECT_GT(samples_where(out, on_plank), 10) << "the robot never walked along the plank";
  const std::string law = out.report.at("law").get<std::string>();
  EXPECT_NE(law.find("unmodified everywhere"), std::string::npos) << law;
  const std::string rule = out.report.at("narrow_terrain_rule").get<std::string>();
  EXPECT_NE(rule.find("line-up target"), std::string::npos) << rule;
  EXPECT_NE(rule.find("staging point 2.33 m before the entry"), std::string::npos) << rule;
  EXPECT_NE(rule.find("the law (6)/(7) unmodified"), std::string::npos) << rule;
}

// A start whose run fails a planning cycle on narrow terrain (24.3 s, on the plank at x = -0.73):
// stopped there and restarted, the robot fell off a ramp in such a run (before
// NavigatorParams::keep_narrow_plan_on_failure, 2026-12-25); it walks on now and crosses (53.3 s).
// (The start changes when the open-terrain rule does: (-7, -3, 1) until targets were held to T,
// then (-7.08, -1.67, 1.39) until the plan's clock was held; with the rule of the day neither fails
// a cycle on narrow terrain. Pick another from `tests/bench/bridge_random_starts.py --set
// narrow_terrain.heading_hold=false` if this one stops failing one.)
TEST(NavSession, BridgeCrossesWithTheLawUnmodifiedThroughAFailedCycleOnNarrowTerrain) {
  testing::AllowLogWarnings allow;
  const std::string path = variant("bridge", [](Scenario* s) { s->robot.start = {-4.57, 0.56, 0.89}; }, "bridge-start-slanted");
  const RunOutput out = run(path, "sensed", "ptc", 300.0, -1.0, {"narrow_terrain.heading_hold=false"});
  expect_success(out);
  EXPECT_GT(samples_where(out, on_plank), 10) << "the robot never walked along the plank";
  bool went_on = false;
  for (const std::string& e : out.result.events) went_on = went_on || e.find("goes on with the last plan") != std::string::npos;
  EXPECT_TRUE(went_on) << "no planning cycle failed on narrow terrain: the test no longer covers the case";
}

TEST(NavSession, BridgeDetourGoesAround) {
  const RunOutput out = run("bridge-detour");
  expect_success(out);
  EXPECT_EQ(samples_where(out, on_plank), 0) << "the robot climbed the bridge though a cheaper way around exists";
  EXPECT_GT(samples_where(out, on_detour), 5);
}

TEST(NavSession, Grassland) {
  expect_success(run("grassland"));
}

// --- faults: the robot is stopped, the reason is given, the exit status is distinct ---

void expect_stopped(const RunOutput& out) {
  EXPECT_TRUE(out.result.stop_commanded);
  EXPECT_TRUE(out.report["stop_commanded"].get<bool>());
  EXPECT_FALSE(out.result.reason.empty());
  EXPECT_FALSE(out.report["reason"].get<std::string>().empty());
  EXPECT_EQ(out.report["exit_code"].get<int>(), out.exit_code);
}

TEST(NavSessionFaults, GoalInsideAnObstacle) {
  testing::AllowLogWarnings allow;
  const std::string path = variant("indoor", [](Scenario* s) { s->goals = {Goal{{0.5, -6.5}, std::nullopt}}; },
                                   "goal-in-obstacle");
  // Refused when the scenario is loaded, before a backend exists (nothing moves), naming the goal,
  // its line and the obstacle: the scenario rules of `scenario check`.
  try {
    (void)run(path, "exact", "ptc", 60.0);
    FAIL() << "a goal inside an obstacle was accepted";
  } catch (const std::runtime_error& e) {  // LoadError
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":"), std::string::npos) << what;
    EXPECT_NE(what.find("goals[0]: the goal is in collision with obstacles["), std::string::npos) << what;
  }
}

// Indoor with goal 1 fine and goal 2 inside a closed pen of walls (centre (-6, 6), 2.4 m square).
std::string pen_variant() {
  return variant(
      "indoor",
      [](Scenario* s) {
        s->goals = {Goal{{-4.0, -8.0}, std::nullopt}, Goal{{-6.0, 6.0}, std::nullopt}};
        for (const auto& [c, sz] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
                 {{-6.0, 7.2, 0.5}, {2.6, 0.2, 1.0}}, {{-6.0, 4.8, 0.5}, {2.6, 0.2, 1.0}},
                 {{-7.2, 6.0, 0.5}, {0.2, 2.6, 1.0}}, {{-4.8, 6.0, 0.5}, {0.2, 2.6, 1.0}}}) {
          BoxObstacle b;
          b.center = c;
          b.size = sz;
          s->obstacles.emplace_back(b);
        }
      },
      "goal-unreachable");
}

// Goal 1 reached, goal 2 (in the pen) not: a planner fault, the robot stopped.
void expect_pen_fault(const RunOutput& out) {
  EXPECT_TRUE(out.result.goals[0].reached);
  EXPECT_FALSE(out.result.goals[1].reached);
  EXPECT_EQ(out.result.outcome, RunOutcome::kPlannerFault);
  EXPECT_EQ(out.exit_code, kExitPlannerFault);
  expect_stopped(out);
}

TEST(NavSessionFaults, GoalUnreachableMidRun) {
  testing::AllowLogWarnings allow;
  // On the exact map the pen is known once goal 1 is reached: a planner fault at once.
  expect_pen_fault(run(pen_variant(), "exact", "ptc", 120.0));
}

// The same pen on the sensed map: the robot goes and looks (plans while the pen's far walls are
// unseen, planner.partial_plans if it looks cut off from afar), and once the map shows the pen
// closed with the robot at the nearest point it can reach, the run ends as a planner fault —
// not a walk round the pen until the timeout (measured 2026-12-25: the fault at 74.2 s, the robot
// 2.6 m from the pen's centre, its walls at 1.2 m).
TEST(NavSessionFaults, GoalWalledOffOnTheSensedMapEndsBesideTheWalls) {
  testing::AllowLogWarnings allow;
  const RunOutput out = run(pen_variant(), "sensed", "ptc", 300.0);
  expect_pen_fault(out);
  EXPECT_LT(out.result.sim_time, 150.0) << "it should give up once the pen is seen closed";
  ASSERT_FALSE(out.result.trajectory.empty());
  const Eigen::Vector3d end = out.result.trajectory.back().p_W;
  EXPECT_LT(std::hypot(end.x() + 6.0, end.y() - 6.0), 3.5) << "the robot did not go and look";
}

// The injected planner faults (every cycle fails from fault_after on): a planner fault after the
// allowed failures in a row, the robot stopped.
void expect_planner_fault_after_failures(const RunOutput& out) {
  EXPECT_EQ(out.result.outcome, RunOutcome::kPlannerFault);
  EXPECT_EQ(out.exit_code, kExitPlannerFault);
  EXPECT_GE(out.result.plan_failures, 5);
  expect_stopped(out);
}

TEST(NavSessionFaults, PlannerFailingRepeatedly) {
  testing::AllowLogWarnings allow;
  const RunOutput out = run("indoor", "exact", "ptc", 60.0, /*fault_after=*/3.0);
  expect_planner_fault_after_failures(out);
  EXPECT_NE(out.result.reason.find("in a row"), std::string::npos) << out.result.reason;
}

// Planning failing for good while the robot is on the ramp (the bridge at 30 s, trunk 0.2 m up):
// the robot walks on with its last plan through the failed cycles instead of halting on the slope,
// and the run still ends as a planner fault after max_plan_failures, the robot stopped.
TEST(NavSessionFaults, PlannerFailingOnTheRampWalksOnThenStops) {
  testing::AllowLogWarnings allow;
  // From 31.5 s every planning cycle fails: the robot is then 0.13 m up the west ramp (x = -2.5;
  // 30 s before targets were held to T, when it walked faster).
  const double fault_after = 31.5;
  const RunOutput out = run("bridge", "sensed", "ptc", 120.0, fault_after);
  expect_planner_fault_after_failures(out);
  EXPECT_EQ(out.result.falls, 0);
  // Between the first failed cycle and the fault the robot kept walking up the ramp, and it stayed
  // on it (stopped there instead, it stood for 0.4 s, then tipped off the ramp's side: y -0.55 m
  // and the trunk 0.17 m lower 1.3 s after the stop, 2026-12-25).
  const auto& tr = out.result.trajectory;
  ASSERT_FALSE(tr.empty());
  Eigen::Vector3d at_first{0, 0, 0};  // the pose as the first cycle failed (0.1 s after fault_after)
  for (const PoseSample& p : tr)
    if (p.t <= fault_after + 0.11) at_first = p.p_W;
  EXPECT_GT(at_first.z(), 0.4) << "not on the ramp when planning failed: the test no longer covers the case";
  double progress = 0.0, off = 0.0;
  for (const PoseSample& p : tr) {
    if (p.t <= fault_after + 0.11) continue;
    if (p.t <= out.result.sim_time + 1e-9) progress = std::max(progress, p.p_W.x() - at_first.x());
    off = std::max(off, std::abs(p.p_W.y()));
  }
  std::printf("up the ramp %.3f m during the failed cycles, at most %.3f m off its centre line\n", progress, off);
  EXPECT_GT(progress, 0.1) << "the robot stood on the ramp through the failed cycles";
  EXPECT_LT(off, 0.1) << "the robot left the ramp";
}

TEST(NavSessionFaults, AFall) {
  testing::AllowLogWarnings allow;
  const std::string path = variant(
      "indoor",
      [](Scenario* s) {
        s->disturbances = {Kick{3.0, {0.0, 0.0, 0.0}}};
        std::get<Kick>(s->disturbances[0]).impulse = {0.0, 120.0, 40.0};  // 10 m/s sideways and up: no A1 survives
      },
      "fall");
  const RunOutput out = run(path, "exact", "ptc", 60.0);
  EXPECT_EQ(out.result.falls, 1);
  EXPECT_EQ(out.result.outcome, RunOutcome::kRobotFault);
  EXPECT_EQ(out.exit_code, kExitRobotFault);
  EXPECT_NE(out.result.reason.find("fell"), std::string::npos) << out.result.reason;
  expect_stopped(out);
}

}  // namespace
}  // namespace ptnav::app
