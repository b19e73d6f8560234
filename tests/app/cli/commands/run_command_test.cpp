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

TEST(RunCommand, GoalInsideAnObstacleIsRefusedBeforeAnythingMoves) {
  // It used to retry 5 planning cycles and end in a planner fault; the README says it fails at once.
  Scenario s = load_scenario(resolve_scenario_path("indoor"));
  s.goals = {Goal{{0.5, -6.5}, std::nullopt}};  // inside the box at (0.5, -6.5)
  s.name = "cli-goal-in-obstacle";
  const auto dir = std::filesystem::temp_directory_path();
  const std::string scen = (dir / "ptnav_cli_goal.yaml").string();
  const std::string report = (dir / "ptnav_cli_goal.json").string();
  save_scenario(s, scen);
  std::filesystem::remove(report);
  const auto r = testing::run_command(bin() + " run " + scen + " --headless --fast --map exact --timeout 30 --report " + report);
  EXPECT_EQ(r.status, kExitBadInput) << r.output;
  EXPECT_NE(r.output.find(scen + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(": goals[0]: the goal is in collision with obstacles["), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("spawn"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(report)) << "a refused run wrote a report";
}

TEST(RunCommand, TimeoutWritesTheReportWithTheRobotStopped) {
  const std::string report = (std::filesystem::temp_directory_path() / "ptnav_cli_timeout.json").string();
  std::filesystem::remove(report);
  const auto r = testing::run_command(bin() + " run indoor --headless --fast --backend kinematic --map exact --timeout 2 --report " + report);
  EXPECT_EQ(r.status, kExitTimeout) << r.output;
  const nlohmann::json j = read_report(report);
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["exit_code"], kExitTimeout);
  EXPECT_FALSE(j["goals"][0]["reached"].get<bool>());
  EXPECT_TRUE(j["stop_commanded"].get<bool>());
  // The goal it was pursuing gets the robot's final pose; it was not reached, so it has no time (null).
  EXPECT_TRUE(j["goals"][0]["final_pose"].is_object());
  EXPECT_TRUE(j["goals"][0]["time_s"].is_null());
  for (const char* key : {"collisions", "falls", "min_clearance_m", "path_length_m", "replans", "arrival_time_error",
                          "planner_time_s", "control_loop"})
    EXPECT_TRUE(j.contains(key)) << key;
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

// Fault cases (issue 15): outputs that cannot be written, signals, huge inputs.
TEST(RunCommandFaults, RecordingToAFullDiskIsAClearErrorAndTheDeviceStays) {
  const auto r = testing::run_command(bin() + " run indoor --headless --fast --backend kinematic --map exact --timeout 3 --rrd /dev/full");
  EXPECT_NE(r.output.find("recording '/dev/full' is incomplete"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full")) << "/dev/full was replaced";
  EXPECT_FALSE(std::filesystem::exists("/dev/full.tmp"));
  // The report to a full disk: a clear error, exit 3 (cannot write an output).
  const auto rep = testing::run_command(bin() + " run indoor --headless --fast --backend kinematic --map exact --timeout 3 --report /dev/full");
  EXPECT_EQ(rep.status, kExitIoError) << rep.output;
  EXPECT_NE(rep.output.find("cannot write the report '/dev/full'"), std::string::npos) << rep.output;
  EXPECT_TRUE(std::filesystem::is_character_file("/dev/full"));
}

TEST(RunCommandFaults, RecordingIntoAVanishedDirectoryFailsBeforeTheRun) {
  const auto dir = std::filesystem::temp_directory_path() / "ptnav_vanished_dir";
  std::filesystem::remove_all(dir);
  const auto r = testing::run_command(bin() + " run indoor --headless --fast --backend kinematic --map exact --rrd " + (dir / "x.rrd").string() +
                                      " --report " + (dir / "x.json").string());
  EXPECT_EQ(r.status, kExitIoError) << r.output;
  EXPECT_NE(r.output.find("cannot write recording '" + (dir / "x.rrd").string() + "'"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(RunCommandFaults, SigtermAndSigintStopTheRobotAndFlushReportAndRecording) {
  for (const char* sig : {"TERM", "INT"}) {
    SCOPED_TRACE(sig);
    const auto dir = std::filesystem::temp_directory_path() / (std::string("ptnav_signal_") + sig);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string report = (dir / "r.json").string(), rrd = (dir / "r.rrd").string();
    // Real time (no --fast), so the run is still going when the signal comes after 2 s.
    const auto r = testing::run_command("sh -c '" + bin() + " run indoor --headless --backend kinematic --map exact --report " +
                                        report + " --rrd " + rrd + " & pid=$!; sleep 2; kill -" + sig +
                                        " $pid; wait $pid; echo exit=$?'");
    EXPECT_NE(r.output.find("exit=" + std::to_string(kExitFailure)), std::string::npos) << r.output;
    std::ifstream in(report);
    ASSERT_TRUE(in.good()) << r.output;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["outcome"], "stopped");
    EXPECT_TRUE(j["stop_commanded"].get<bool>());
    EXPECT_GT(j["sim_time_s"].get<double>(), 0.0);
    EXPECT_TRUE(std::filesystem::exists(rrd)) << r.output;
    EXPECT_GT(std::filesystem::file_size(rrd), 1000u);
    EXPECT_FALSE(std::filesystem::exists(rrd + ".tmp"));
  }
}

TEST(RunCommandFaults, HugeYamlAndTenThousandObstaclesAreGraceful) {
  const auto dir = std::filesystem::temp_directory_path();
  // A 100 MB YAML file: refused by size before it is read.
  const std::string big = (dir / "ptnav_100mb.yaml").string();
  {
    std::ofstream out(big);
    out << "name: big\ndescription: \"";
    const std::string chunk(1 << 20, 'x');
    for (int i = 0; i < 100; ++i) out << chunk;
    out << "\"\n";
  }
  auto r = testing::run_command(bin() + " scenario check " + big);
  EXPECT_EQ(r.status, kExitBadInput) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("YAML input is limited to 16 MB"), std::string::npos) << r.output.substr(0, 500);
  std::filesystem::remove(big);
  // 10 000 small boxes on a 20 x 20 m floor: checked and planned (a path or a clear failure).
  Scenario s;
  s.name = "ten-thousand";
  s.bounds = {{-10, -10}, {10, 10}};
  s.robot.start = {-9.5, -9.5, 0};
  s.goals = {Goal{{9.5, 9.5}, std::nullopt}};
  for (int i = 0; i < 100; ++i) {
    for (int k = 0; k < 100; ++k) {
      s.obstacles.push_back(BoxObstacle{{-8.0 + 0.16 * i, -8.0 + 0.16 * k, 0.05}, {0.02, 0.02, 0.1}, 0.0});
    }
  }
  const std::string many = (dir / "ptnav_10k.yaml").string();
  save_scenario(s, many);
  r = testing::run_command(bin() + " scenario check " + many);
  EXPECT_EQ(r.status, kExitOk) << r.output.substr(0, 500);
  EXPECT_NE(r.output.find("10000 obstacles"), std::string::npos) << r.output.substr(0, 500);
  r = testing::run_command("sh -c 'start=$(date +%s.%N); " + bin() + " plan " + many +
                           " --budget 2; echo exit=$?; echo seconds=$(echo \"$(date +%s.%N) - $start\" | bc)'");
  const std::size_t at = r.output.find("exit=");
  std::printf("[ 10k obstacles ] plan: %s\n", at == std::string::npos ? r.output.c_str() : r.output.substr(at).c_str());
  EXPECT_TRUE(r.output.find("exit=0") != std::string::npos || r.output.find("exit=1") != std::string::npos) << r.output;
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
