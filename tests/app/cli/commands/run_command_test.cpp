// Tests app/cli/commands/run_command.cpp through the real binary: exit statuses and the report file.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"
#include "tests/json_schema.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

// Reads a run report and checks it against its format, app/nav/run_report.schema.json.
nlohmann::json read_report(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  if (!in.good()) return {};
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(testing::schema_report(testing::load_schema("app/nav/run_report.schema.json"), j), "") << path;
  return j;
}

TEST(RunCommand, GoalInsideAnObstacleIsAPlannerFaultWithReport) {
  Scenario s = load_scenario(resolve_scenario_path("indoor"));
  s.goals = {Goal{{0.5, -6.5}, std::nullopt}};  // inside the box at (0.5, -6.5)
  s.name = "cli-goal-in-obstacle";
  const auto dir = std::filesystem::temp_directory_path();
  const std::string scen = (dir / "ptnav_cli_goal.yaml").string();
  const std::string report = (dir / "ptnav_cli_goal.json").string();
  save_scenario(s, scen);
  std::filesystem::remove(report);
  const auto r = testing::run_command(bin() + " run " + scen + " --headless --fast --map exact --timeout 30 --report " + report);
  EXPECT_EQ(r.status, kExitPlannerFault) << r.output;
  EXPECT_NE(r.output.find("robot commanded to stop"), std::string::npos) << r.output;
  const nlohmann::json j = read_report(report);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["outcome"], "planner fault");
  EXPECT_TRUE(j["reason"].is_string());
  EXPECT_EQ(j["exit_code"], kExitPlannerFault);
  EXPECT_FALSE(j["goals"][0]["reached"].get<bool>());
  EXPECT_TRUE(j["stop_commanded"].get<bool>());
  // The goal it was pursuing gets the robot's final pose; no plan ever ran, so the planner's statistics are empty (null).
  EXPECT_TRUE(j["goals"][0]["final_pose"].is_object());
  EXPECT_TRUE(j["goals"][0]["time_s"].is_null());
  EXPECT_EQ(j["planner_time_s"]["search"]["count"], 0);
  EXPECT_TRUE(j["planner_time_s"]["search"]["mean"].is_null());
}

// A successful run on the ideal robot: per goal the time, the final pose, position and heading
// error; trajectory rows [t, x, y, z, yaw] in time order; the key paths other tools read.
TEST(RunCommand, ReportOfASuccessfulRunHasGoalsPosesAndTimedTrajectory) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string scen = (dir / "ptnav_cli_heading.yaml").string();
  const std::string report = (dir / "ptnav_cli_heading.json").string();
  std::ofstream(scen) << "name: cli-heading\nbounds: {min: [-4, -4], max: [4, 4]}\nrobot: {start: [0, 0, 0]}\n"
                         "goals: [[2, 0], [2, 2, 1.0]]\n";
  std::filesystem::remove(report);
  const auto r = testing::run_command(bin() + " run " + scen +
                                      " --headless --fast --backend kinematic --map exact --timeout 60 --report " + report);
  ASSERT_EQ(r.status, kExitOk) << r.output;
  const nlohmann::json j = read_report(report);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_EQ(j["outcome"], "all goals reached");
  EXPECT_TRUE(j["reason"].is_null());
  ASSERT_EQ(j["goals"].size(), 2u);
  for (const auto& g : j["goals"]) {
    EXPECT_TRUE(g["reached"].get<bool>());
    EXPECT_LE(g["position_error_m"].get<double>(), 0.25 + 1e-9);  // nav.goal_tolerance
    EXPECT_GT(g["time_s"].get<double>(), 0.0);
  }
  EXPECT_TRUE(j["goals"][0]["heading_error_rad"].is_null()) << "goal 1 has no heading";
  EXPECT_EQ(j["goals"][1]["yaw_rad"], 1.0);
  EXPECT_TRUE(j["goals"][1]["heading_error_rad"].is_number());
  EXPECT_LE(j["goals"][0]["time_s"].get<double>(), j["goals"][1]["time_s"].get<double>());
  const auto& rows = j["trajectory"];
  ASSERT_GT(rows.size(), 10u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_GE(rows[i][0].get<double>(), rows[i - 1][0].get<double>());
  EXPECT_NEAR(rows[1][0].get<double>() - rows[0][0].get<double>(), 0.05, 0.003);
  // The last row is the end of the run: at the last goal, with the final pose's heading.
  const auto& last = rows.back();
  EXPECT_NEAR(last[1].get<double>(), j["goals"][1]["final_pose"]["x_m"].get<double>(), 0.05);
  EXPECT_NEAR(last[4].get<double>(), j["goals"][1]["final_pose"]["yaw_rad"].get<double>(), 0.05);
  // Key paths that scripts read (issue 14): keep them.
  EXPECT_TRUE(j["arrival_time_error"]["r_at_T"]["mean"].is_number() || j["arrival_time_error"]["r_at_T"]["mean"].is_null());
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
}

TEST(RunCommand, BadOptionsAreBadInput) {
  EXPECT_EQ(testing::run_command(bin() + " run indoor --headless --map fuzzy").status, kExitBadInput);
  EXPECT_EQ(testing::run_command(bin() + " run no-such-scenario --headless").status, kExitBadInput);
  const auto r = testing::run_command(bin() + " run indoor --headless --backend kinematic --map sensed");
  EXPECT_EQ(r.status, kExitBadInput);
  EXPECT_NE(r.output.find("LiDAR"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ptnav::app
