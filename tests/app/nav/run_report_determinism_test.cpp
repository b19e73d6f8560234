// Tests app/nav/run_report.hpp: determinism of the report. Two runs with the same scenario, seed
// and options give identical reports apart from kWallClockReportFields (issue 15, item 6): same
// trajectory, same events (whose texts carry no wall-clock figures), same statistics.
#include "app/nav/run_report.hpp"

#include <gtest/gtest.h>

#include "app/config/app_config.hpp"
#include "app/cli/nav_session.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

nlohmann::json report_of(const std::string& scenario, const std::string& backend, const std::string& map,
                         double budget_s = -1.0) {
  RunRequest r;
  r.scenario = scenario;
  r.fast = true;
  r.headless = true;
  r.backend = backend;
  r.map = map;
  r.seed = 7;
  r.timeout_s = 120.0;
  AppConfig config = load_app_config(default_config_path());
  if (budget_s > 0.0) config.planner.budget_s = budget_s;
  return run_navigation(r, config).report;
}

void expect_identical_apart_from_wall_clock(const std::string& scenario, const std::string& backend,
                                            const std::string& map) {
  testing::AllowLogWarnings allow;  // transient planning warnings are part of some runs
  const nlohmann::json a = report_of(scenario, backend, map), b = report_of(scenario, backend, map);
  ASSERT_FALSE(a["trajectory"].empty());
  const nlohmann::json da = without_wall_clock(a), db = without_wall_clock(b);
  EXPECT_EQ(da, db) << nlohmann::json::diff(da, db).dump(1);
  // The stripped fields were really there (so the list stays in step with the report).
  for (const char* field : kWallClockReportFields) EXPECT_TRUE(a.contains(nlohmann::json::json_pointer(field))) << field;
  EXPECT_FALSE(da.contains("wall_time_s"));
}

TEST(RunReport, IndoorKinematicRunsAreIdenticalApartFromWallClock) {
  expect_identical_apart_from_wall_clock("indoor", "kinematic", "exact");
}

TEST(RunReport, BridgeDetourSimulatedRunsAreIdenticalApartFromWallClock) {
  expect_identical_apart_from_wall_clock("bridge-detour", "sim", "sensed");
}

// The plank and ramps: the narrow-terrain rule reads the corridor record the planning worker makes.
// It once took effect whenever the worker's cycle got to it, so two runs differed (62.5-68.4 s sim
// over seven runs of one start); it now takes effect when the control thread adopts the cycle.
TEST(RunReport, BridgeSimulatedRunsAreIdenticalApartFromWallClock) {
  expect_identical_apart_from_wall_clock("bridge", "sim", "sensed");
}

// --fast does not enforce the planner's time budget (planner.budget_s), only its work budgets, so
// a slow or loaded machine cannot change a run: a budget no plan can meet gives the same report
// as the default one. (With the budget enforced, every plan ran out of time and the run ended in
// a planner fault.)
TEST(RunReport, FastRunsDoNotDependOnThePlannersTimeBudget) {
  testing::AllowLogWarnings allow;
  const nlohmann::json a = report_of("bridge-detour", "kinematic", "exact");
  const nlohmann::json b = report_of("bridge-detour", "kinematic", "exact", 1e-9);
  EXPECT_EQ(a["outcome"], "all goals reached");
  const nlohmann::json da = without_wall_clock(a), db = without_wall_clock(b);
  EXPECT_EQ(da, db) << nlohmann::json::diff(da, db).dump(1);
}

}  // namespace
}  // namespace ptnav::app
