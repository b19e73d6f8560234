// Tests `ptnav walk` (app/cli/commands/walk_command.cpp): the JSON report, timed commands, bad input,
// the --rrd recording (read back by the independent decoder, tests/web/rrd_decode.cjs).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli/cli.hpp"
#include "tests/app/rerun/independent_decode.hpp"
#include "tests/json_schema.hpp"
#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

// Reads a `walk --json` report and checks it against its format, app/cli/commands/walk.schema.json.
nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str());
  EXPECT_EQ(schema_report(load_schema("app/cli/commands/walk.schema.json"), j), "") << path;
  return j;
}

TEST(WalkCommand, WritesTheReport) {
  const std::string out = "/tmp/ptnav_walk_test.json";
  const CommandResult r = run_command(bin() + " walk --cmd 0.5,0,0 --duration 3 --json " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(out);
  EXPECT_EQ(j["schema_version"], 1);
  EXPECT_NEAR(j["mean_velocity"]["v_x_m_s"].get<double>(), 0.5, 0.05);
  EXPECT_FALSE(j["fallen"].get<bool>());
  EXPECT_GT(j["distance_m"].get<double>(), 1.0);
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
}

TEST(WalkCommand, FollowsTimedCommands) {
  const std::string out = "/tmp/ptnav_walk_timed.json";
  const CommandResult r = run_command(bin() + " walk --cmds \"0:0.5,0,0;2:0,0,0.8\" --duration 5 --json " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(out);
  EXPECT_EQ(j["commands"].size(), 2u);
  EXPECT_EQ(j["commands"][1]["t_s"], 2.0);
  EXPECT_EQ(j["commands"][1]["omega_rad_s"], 0.8);
  EXPECT_GT(j["final_yaw_rad"].get<double>(), 1.0) << "turned for 3 s at 0.8 rad/s";
}

TEST(WalkCommand, NanCommandIsAnErrorNamingTheOption) {
  const CommandResult r = run_command(bin() + " walk --cmd nan,0,0 --duration 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("--cmd"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not finite"), std::string::npos) << r.output;
}

TEST(WalkCommand, MalformedUrdfIsAnErrorNamingTheFile) {
  const std::string path = "/tmp/ptnav_bad_a1.urdf";
  std::ofstream(path) << "<robot name='a1'><link name='trunk'>\n";
  const CommandResult r = run_command(bin() + " walk --urdf " + path + " --duration 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(path), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("malformed URDF"), std::string::npos) << r.output;
}

TEST(WalkCommand, MissingMeshIsAnErrorNamingScenarioAndField) {
  const CommandResult r = run_command(bin() + " walk tests/physics/testdata/missing_mesh.yaml --duration 1");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("missing_mesh.yaml: obstacles[1].mesh.file"), std::string::npos) << r.output;
}

// The values of the Scalars of entity `path`, in logged order.
std::vector<double> scalars_of(const nlohmann::json& doc, const std::string& path) {
  std::vector<double> out;
  for (const auto& c : rrd::chunks_of(doc, path)) {
    if (!c["columns"].contains("Scalars:scalars")) continue;
    for (const auto& row : c["columns"]["Scalars:scalars"]) out.push_back(row[0].get<double>());
  }
  return out;
}

TEST(WalkCommand, RrdRecordsWorldAnimatedRobotPathAndSeries) {
  const std::string out = (std::filesystem::temp_directory_path() / "ptnav_walk_test.rrd").string();
  std::filesystem::remove(out);
  const CommandResult r = run_command(bin() + " walk indoor --cmd 0.4,0,0.2 --duration 1.5 --rrd " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json doc = rrd::independent_decode(out);
  ASSERT_TRUE(doc.contains("messages"));
  std::set<std::string> paths;
  for (const auto& m : doc["messages"]) {
    if (m["kind"] == "ArrowMsg" && m["store"]["kind"] == 1) paths.insert(m["chunk"]["entity_path"].get<std::string>());
  }
  for (const char* p : {"/world/obstacles/boxes", "/world/obstacles/cylinder_0", "/world/terrain", "/world/goals",
                        "/world/robot", "/world/robot/heading", "/world/a1/trunk", "/world/a1/FR_calf",
                        "/world/robot_path", "/plots/cmd/vx", "/plots/cmd/vx_achieved", "/plots/cmd/vy_achieved",
                        "/plots/cmd/wz_achieved", "/plots/attitude/roll", "/plots/attitude/pitch", "/log"}) {
    EXPECT_TRUE(paths.count(p)) << p;
  }
  // 25 Hz of sim time over 1.5 s, both ends: 38 samples of every series.
  const std::vector<double> cmd_vx = scalars_of(doc, "/plots/cmd/vx");
  const std::vector<double> vx = scalars_of(doc, "/plots/cmd/vx_achieved");
  const std::vector<double> wz = scalars_of(doc, "/plots/cmd/wz");
  EXPECT_EQ(cmd_vx.size(), 38u);
  EXPECT_EQ(vx.size(), cmd_vx.size());
  EXPECT_EQ(scalars_of(doc, "/plots/attitude/pitch").size(), cmd_vx.size());
  ASSERT_FALSE(cmd_vx.empty());
  EXPECT_NEAR(*std::max_element(cmd_vx.begin(), cmd_vx.end()), 0.4, 1e-9);
  EXPECT_NEAR(*std::max_element(wz.begin(), wz.end()), 0.2, 1e-9);
  EXPECT_GT(*std::max_element(vx.begin(), vx.end()), 0.1) << "the robot moves forward";
}

TEST(WalkCommand, UnwritableRrdIsAnIoErrorBeforeTheWalk) {
  const CommandResult r = run_command(bin() + " walk --duration 30 --rrd /nonexistent-dir/walk.rrd");
  EXPECT_EQ(r.status, app::kExitIoError) << r.output;
  EXPECT_NE(r.output.find("/nonexistent-dir/walk.rrd"), std::string::npos) << r.output;
}

TEST(WalkCommand, ReportAndRecordingCannotBothGoToStdout) {
  const CommandResult r = run_command(bin() + " walk --duration 1 --json - --rrd -");
  EXPECT_EQ(r.status, app::kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("--json"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace ptnav::testing
