// Tests app/nav/run_report.cpp against its format, app/nav/run_report.schema.json: reports of
// successful, failed and empty runs validate; the schema documents every field; the validator
// (tests/json_schema.hpp) rejects what the format forbids.
#include "app/nav/run_report.hpp"

#include <cmath>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "tests/json_schema.hpp"

namespace ptnav::app {
namespace {

using nlohmann::json;

const json& schema() {
  static const json s = testing::load_schema("app/nav/run_report.schema.json");
  return s;
}

RunInfo info() { return RunInfo{"unit", "kinematic", "ptc", "exact", "ptnav", true, 7, "PT law (7)", "off", false}; }

// A run that reached its two goals (the second with a heading), with samples in every statistic.
RunResult reached() {
  RunResult r;
  r.outcome = RunOutcome::kAllGoalsReached;
  r.goals = {GoalResult{.position = {1, 0}, .yaw = std::nullopt, .reached = true, .time = 2.0, .leg_time = 2.0, .attempted = true,
                        .final_pose = {0.8, 0.05, 0.1}},
             GoalResult{.position = {1, 1}, .yaw = 3.0, .reached = true, .time = 4.5, .leg_time = 2.5,
                        .attempted = true, .final_pose = {0.9, 0.8, -3.0}}};
  r.sim_time = 4.5;
  r.wall_time = 0.5;
  r.min_clearance = 0.7;
  r.path_length = 2.2;
  r.replans = 2;
  for (double x : {0.001, 0.002}) {
    r.planner_total_s.add(x);
    r.planner_search_s.add(x);
    r.planner_optimise_s.add(x);
  }
  r.map_update_s.add(0.01);
  r.tick_compute_s.add(1e-5);
  r.arrival.error.add(-0.5);
  r.arrival.abs_error.add(0.5);
  r.arrival.arrived = 1;
  r.arrival.r_at_T.add(0.02);
  r.events = {"t=0.00 s: run"};
  r.trajectory = {PoseSample{0.0, {0, 0, 0.3}, 0.0}, PoseSample{0.05, {0.01, 0, 0.3}, 0.01}};
  return r;
}

TEST(RunReport, ASuccessfulRunValidatesWithGoalErrorsAndTimedRows) {
  const json j = run_report_json(info(), reached(), 0);
  EXPECT_EQ(testing::schema_report(schema(), j), "");
  EXPECT_EQ(j["schema_version"], kRunReportSchemaVersion);
  EXPECT_TRUE(j["reason"].is_null());
  EXPECT_NEAR(j["goals"][0]["position_error_m"].get<double>(), std::hypot(0.2, 0.05), 1e-12);
  EXPECT_TRUE(j["goals"][0]["heading_error_rad"].is_null());
  // -3.0 - 3.0 = -6.0 rad, wrapped into [-pi, pi): 2 pi - 6 = 0.283 rad.
  EXPECT_NEAR(j["goals"][1]["heading_error_rad"].get<double>(), 2 * M_PI - 6.0, 1e-12);
  EXPECT_EQ(j["trajectory"][1], json({0.05, 0.01, 0.0, 0.3, 0.01}));
  EXPECT_EQ(j["arrival_time_error"]["r_at_T"]["mean"], 0.02);
  EXPECT_EQ(j["real_time_factor"], 9.0);
}

TEST(RunReport, EmptyStatisticsAreNullNeverZero) {
  RunResult r;  // nothing happened: no samples anywhere
  r.outcome = RunOutcome::kPlannerFault;
  r.reason = "the planner failed";
  r.goals = {GoalResult{.position = {1, 0}, .yaw = std::nullopt}};
  const json j = run_report_json(info(), r, 5);
  EXPECT_EQ(testing::schema_report(schema(), j), "");
  for (const char* k : {"mean", "min", "max", "stddev"}) {
    EXPECT_TRUE(j["planner_time_s"]["total"][k].is_null()) << k;
    EXPECT_TRUE(j["arrival_time_error"]["r_at_T"][k].is_null()) << k;
    EXPECT_TRUE(j["control_loop"]["period_s"][k].is_null()) << k;
  }
  EXPECT_TRUE(j["arrival_time_error"]["mean_s"].is_null());
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  EXPECT_TRUE(j["goals"][0]["final_pose"].is_null()) << "never pursued";
  EXPECT_TRUE(j["goals"][0]["time_s"].is_null());
  EXPECT_EQ(j["reason"], "the planner failed");
}

// Every property the schema names says what it is (and, through its key, its unit).
TEST(RunReport, TheSchemaDescribesEveryField) {
  std::function<void(const json&, const std::string&)> walk = [&](const json& s, const std::string& at) {
    const json props = s.value("properties", json::object()), defs = s.value("$defs", json::object());
    for (const auto& [k, p] : props.items()) {
      EXPECT_TRUE(p.contains("description")) << at << "/" << k;
      walk(p, at + "/" + k);
    }
    if (s.contains("items") && s["items"].is_object()) walk(s["items"], at + "[]");
    for (const auto& [k, d] : defs.items()) {
      EXPECT_TRUE(d.contains("description")) << "$defs/" << k;
      walk(d, "$defs/" + k);
    }
  };
  for (const char* f : {"app/nav/run_report.schema.json", "app/cli/commands/plan.schema.json", "app/cli/commands/walk.schema.json"})
    walk(testing::load_schema(f), f);
}

// The validator finds what the format forbids: an old key, a wrong type, a missing key, another version,
// a trajectory row without time and yaw, an unknown outcome, a negative count, a pose as an array.
TEST(RunReport, TheValidatorRejectsWhatTheFormatForbids) {
  const json good = run_report_json(info(), reached(), 0);
  const auto bad = [&](const std::function<void(json*)>& change) {
    json j = good;
    change(&j);
    return testing::schema_errors(schema(), j);
  };
  EXPECT_FALSE(bad([](json* j) { (*j)["min_clearance"] = 0.7; }).empty()) << "a key the schema does not name";
  EXPECT_FALSE(bad([](json* j) { (*j)["goals"][0]["time_s"] = "2"; }).empty()) << "a wrong type";
  EXPECT_FALSE(bad([](json* j) { j->erase("schema_version"); }).empty()) << "a missing key";
  EXPECT_FALSE(bad([](json* j) { (*j)["schema_version"] = 0; }).empty()) << "another version";
  EXPECT_FALSE(bad([](json* j) { (*j)["trajectory"][0] = json({0.0, 0.0, 0.3}); }).empty()) << "[x, y, z] rows";
  EXPECT_FALSE(bad([](json* j) { (*j)["outcome"] = "done"; }).empty()) << "an unknown outcome";
  EXPECT_FALSE(bad([](json* j) { (*j)["collisions"] = -1; }).empty()) << "below the minimum";
  EXPECT_FALSE(bad([](json* j) { (*j)["goals"][0]["final_pose"] = json({1, 2, 3}); }).empty()) << "pose as an array";
  EXPECT_FALSE(testing::schema_errors(json{{"type", "object"}, {"patternProperties", json::object()}}, json::object()).empty())
      << "a keyword the validator does not know is an error, not skipped";
}

// A long run's trajectory stays bounded (issue 15, soak): 30 min of 0.05 s samples, taken as the
// navigation step takes them, leave at most kMaxTrajectorySamples rows, evenly spaced from t = 0
// to the end, and the report with them (plus the final pose) still validates.
TEST(RunReport, ALongRunsTrajectoryIsBoundedAndEvenlySpaced) {
  std::vector<PoseSample> traj;
  int stride = 1;
  const std::int64_t samples = 36000;  // 1800 s at 20 Hz
  for (std::int64_t i = 0; i < samples; ++i) {
    if (i % stride == 0) append_bounded(&traj, &stride, PoseSample{0.05 * static_cast<double>(i), {0.001 * static_cast<double>(i), 0, 0.3}, 0.0});
    ASSERT_LT(traj.size(), kMaxTrajectorySamples);
  }
  EXPECT_EQ(stride, 4);  // halved at 600 s and at 1200 s
  ASSERT_GT(traj.size(), kMaxTrajectorySamples / 2);
  EXPECT_EQ(traj.front().t, 0.0);
  for (std::size_t i = 1; i < traj.size(); ++i) ASSERT_NEAR(traj[i].t - traj[i - 1].t, 0.2, 1e-9) << "row " << i;
  EXPECT_GT(traj.back().t, 1800.0 - 0.2 - 1e-9) << "the last rows are kept, not the first ones";
  // below the bound nothing changes: 600 s minus one sample keep every 0.05 s sample
  std::vector<PoseSample> short_run;
  int s1 = 1;
  for (std::size_t i = 0; i + 1 < kMaxTrajectorySamples; ++i) append_bounded(&short_run, &s1, PoseSample{0.05 * static_cast<double>(i), {}, 0.0});
  EXPECT_EQ(short_run.size(), kMaxTrajectorySamples - 1);
  EXPECT_EQ(s1, 1);

  RunResult r = reached();
  r.trajectory = traj;
  r.trajectory.push_back(PoseSample{1800.0, {36, 0, 0.3}, 0.0});  // the pose at the end
  const json j = run_report_json(info(), r, 0);
  EXPECT_EQ(testing::schema_report(schema(), j), "");
  r.trajectory.resize(kMaxTrajectorySamples + 2, r.trajectory.back());
  EXPECT_FALSE(testing::schema_errors(schema(), run_report_json(info(), r, 0)).empty()) << "the schema states the bound";
}

}  // namespace

// The report's `law` says what ran: the lead on the law's output (an addition) when there is one,
// and whether the law runs unmodified on narrow terrain.
TEST(RunReport, TheLawStringNamesTheLeadAndTheNarrowTerrainOverride) {
  NarrowTerrainParams hold;
  NarrowTerrainParams law_only;
  law_only.heading_hold = false;
  EXPECT_EQ(describe_law("ptc", law_only), "PT law (7) with allocation (6), then (9) after T, unmodified everywhere");
  const std::string led = describe_law("ptc", law_only, 0.1);
  EXPECT_NE(led.find("led by u + 0.10 s u'"), std::string::npos) << led;
  EXPECT_NE(led.find("otherwise unmodified everywhere"), std::string::npos) << led;
  EXPECT_NE(describe_law("clf", hold).find("heading hold"), std::string::npos);
  EXPECT_EQ(describe_law("clf", hold, 0.1).find("CLF law (9)"), 0u);
}

// The narrow-terrain rule is stated whole, also its longest form (steered targets and the line-up
// with its via points): it was cut at 480 characters until 2026-12-25.
TEST(RunReport, TheNarrowTerrainRuleIsStatedWhole) {
  NarrowTerrainParams n;
  n.heading_hold = false;
  const std::string rule = describe_narrow_rule(n);
  EXPECT_GT(rule.size(), 480u);
  const std::string end = "(an addition to the target choice)";
  ASSERT_GE(rule.size(), end.size());
  EXPECT_EQ(rule.substr(rule.size() - end.size()), end) << rule;
}

}  // namespace ptnav::app
