// Tests `ptnav walk` (app/commands/walk_command.cpp): the JSON report, timed commands, bad input.
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

TEST(WalkCommand, WritesTheReport) {
  const std::string out = "/tmp/ptnav_walk_test.json";
  const CommandResult r = run_command(bin() + " walk --cmd 0.5,0,0 --duration 3 --json " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(out);
  for (const char* key : {"mean_velocity", "max_roll", "max_pitch", "fallen", "distance", "real_time_factor", "collisions"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_NEAR(j["mean_velocity"][0].get<double>(), 0.5, 0.05);
  EXPECT_FALSE(j["fallen"].get<bool>());
  EXPECT_GT(j["distance"].get<double>(), 1.0);
  EXPECT_GT(j["real_time_factor"].get<double>(), 0.0);
}

TEST(WalkCommand, FollowsTimedCommands) {
  const std::string out = "/tmp/ptnav_walk_timed.json";
  const CommandResult r = run_command(bin() + " walk --cmds \"0:0.5,0,0;2:0,0,0.8\" --duration 5 --json " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = read_json(out);
  EXPECT_EQ(j["commands"].size(), 2u);
  EXPECT_GT(j["final_yaw"].get<double>(), 1.0) << "turned for 3 s at 0.8 rad/s";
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

}  // namespace
}  // namespace ptnav::testing
