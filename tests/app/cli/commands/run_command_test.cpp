// Tests app/cli/commands/run_command.cpp through the real binary: exit statuses and the report file.
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli/cli.hpp"
#include "app/config/scenario_io.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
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
  std::ifstream in(report);
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["outcome"], "planner fault");
  EXPECT_EQ(j["exit_code"], kExitPlannerFault);
  EXPECT_FALSE(j["goals"][0]["reached"].get<bool>());
  EXPECT_TRUE(j["stop_commanded"].get<bool>());
  for (const char* key : {"collisions", "falls", "min_clearance", "path_length", "replans", "arrival_time_error",
                          "planner_time", "control_loop"})
    EXPECT_TRUE(j.contains(key)) << key;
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
