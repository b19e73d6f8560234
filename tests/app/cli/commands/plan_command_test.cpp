// Tests `ptnav plan` (app/cli/commands/plan_command.cpp): the JSON report, and the exit codes and
// messages for bad starts/goals, an unreachable goal and an unknown planner; the --rrd recording
// (read back by the independent decoder, tests/web/rrd_decode.cjs).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli/cli.hpp"
#include "tests/app/rerun/independent_decode.hpp"
#include "tests/json_schema.hpp"
#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

// The format of `plan --json` (every report the tests write is checked against it).
constexpr const char* kPlanSchema = "app/cli/commands/plan.schema.json";

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
}

TEST(PlanCommand, WritesTheReportForTheBridge) {
  const std::string out = "/tmp/ptnav_plan_test_bridge.json";
  const CommandResult r = run_command(bin() + " plan bridge --json " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["success"].get<bool>());
  EXPECT_EQ(schema_report(load_schema(kPlanSchema), j), "");
  EXPECT_TRUE(j["compute_time"].contains("search_s"));
  EXPECT_TRUE(j["compute_time"].contains("optimisation_s"));
  EXPECT_GT(j["terrain_cost_integral_m"].get<double>(), 0.0);  // it climbs
  // Rows [t, x, y, vx, vy] every 0.05 s, ending at the goal at rest.
  const auto& rows = j["trajectory"];
  ASSERT_GT(rows.size(), 10u);
  EXPECT_NEAR(rows[1][0].get<double>() - rows[0][0].get<double>(), 0.05, 1e-12);
  const auto& last = rows.back();
  EXPECT_NEAR(last[0].get<double>(), j["duration_s"].get<double>(), 1e-9);
  EXPECT_NEAR(last[1].get<double>(), 6.0, 1e-6);
  EXPECT_NEAR(last[2].get<double>(), 2.0, 1e-6);
  EXPECT_LE(j["max_speed_m_s"].get<double>(), j["limits"]["v_max_m_s"].get<double>() * 1.05);  // optimiser tolerance 5 %
  EXPECT_TRUE(j["within_limits"]["speed"].get<bool>());
}

// --deterministic: the time budget is not enforced (only the node and iteration budgets), so a
// budget no plan can meet gives the same trajectory as the default; without it, it fails.
TEST(PlanCommand, DeterministicIgnoresTheTimeBudget) {
  const auto plan = [](const std::string& flags, const std::string& out) {
    const CommandResult r = run_command(bin() + " plan bridge-detour " + flags + " --json " + out);
    std::ifstream in(out);
    return std::make_pair(r.status, nlohmann::json::parse(in));
  };
  const auto [s1, a] = plan("", "/tmp/ptnav_plan_test_det_a.json");
  const auto [s2, b] = plan("--deterministic --budget 1e-9", "/tmp/ptnav_plan_test_det_b.json");
  ASSERT_EQ(s1, 0);
  ASSERT_EQ(s2, 0);
  EXPECT_FALSE(b["time_budget_enforced"].get<bool>());
  EXPECT_EQ(schema_report(load_schema(kPlanSchema), b), "");
  EXPECT_EQ(a["trajectory"], b["trajectory"]);
  const auto [s3, c] = plan("--budget 1e-9", "/tmp/ptnav_plan_test_det_c.json");
  EXPECT_NE(s3, 0);
  EXPECT_FALSE(c["success"].get<bool>());
  EXPECT_EQ(c["status"], "budget_exhausted");
}

TEST(PlanCommand, BadInputsExitNonZeroSayingWhy) {
  struct Case {
    std::string args;
    int status;
    std::string words;
  };
  // A closed ring of walls around (5, 5) in a 10 x 10 m room.
  const std::string ring = "/tmp/ptnav_plan_test_ring.yaml";
  {
    std::ofstream f(ring);
    f << "name: ring\nbounds: {min: [0, 0], max: [10, 10]}\nrobot: {start: [1, 1, 0]}\ngoals: [[5, 5]]\nobstacles:\n"
         "  - box: {center: [5, 3.5, 0.5], size: [3.2, 0.2, 1.0]}\n  - box: {center: [5, 6.5, 0.5], size: [3.2, 0.2, 1.0]}\n"
         "  - box: {center: [3.5, 5, 0.5], size: [0.2, 3.2, 1.0]}\n  - box: {center: [6.5, 5, 0.5], size: [0.2, 3.2, 1.0]}\n";
  }
  const Case cases[] = {
      {"indoor --goal 0 -9.9", 2, "goal_in_collision"},
      {"indoor --goal 30 0", 2, "goal_out_of_bounds"},
      {"indoor --start -9.95 0", 2, "start_in_collision"},
      {"indoor --start -8 -8 1.5 0", 2, "start_too_fast"},
      {ring, 1, "unreachable"},
      {"indoor --planner astar", 2, "astar"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_command(bin() + " plan " + c.args);
    EXPECT_EQ(r.status, c.status) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.words), std::string::npos) << c.args << "\n" << r.output;
  }
  // A failed plan still writes its report, in the same format: the measurements null, no rows.
  const std::string out = "/tmp/ptnav_plan_test_ring.json";
  std::filesystem::remove(out);
  ASSERT_EQ(run_command(bin() + " plan " + ring + " --json " + out).status, 1);
  std::ifstream in(out);
  ASSERT_TRUE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(schema_report(load_schema(kPlanSchema), j), "");
  EXPECT_EQ(j["status"], "unreachable");
  EXPECT_TRUE(j["duration_s"].is_null());
  EXPECT_TRUE(j["trajectory"].empty());
}

TEST(PlanCommand, RrdRecordsWorldPathsMarkersAndStatus) {
  const auto dir = std::filesystem::temp_directory_path() / "ptnav_plan_test";
  std::filesystem::create_directories(dir);
  const std::string rrd = (dir / "plan.rrd").string(), json = (dir / "plan.json").string();
  std::filesystem::remove(rrd);
  const CommandResult r = run_command(bin() + " plan indoor --json " + json + " --rrd " + rrd);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(json);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json result = nlohmann::json::parse(text.str());
  ASSERT_TRUE(result["success"].get<bool>());
  EXPECT_EQ(schema_report(load_schema(kPlanSchema), result), "");

  const nlohmann::json doc = rrd::independent_decode(rrd);
  ASSERT_TRUE(doc.contains("messages"));
  std::set<std::string> paths;
  for (const auto& m : doc["messages"]) {
    if (m["kind"] == "ArrowMsg" && m["store"]["kind"] == 1) paths.insert(m["chunk"]["entity_path"].get<std::string>());
  }
  for (const char* p : {"/world/obstacles/boxes", "/world/terrain", "/world/goals", "/world/start", "/world/goals/target",
                        "/world/plan/kinodynamic", "/world/plan/trajectory", "/log"}) {
    EXPECT_TRUE(paths.count(p)) << p;
  }
  // The trajectory is coloured by speed: it starts and ends at rest, so its segments differ in colour.
  std::set<std::string> colours;
  for (const auto& c : rrd::chunks_of(doc, "/world/plan/trajectory")) {
    if (!c["columns"].contains("LineStrips3D:colors")) continue;
    for (const auto& row : c["columns"]["LineStrips3D:colors"])
      for (const auto& colour : row) colours.insert(colour.dump());
  }
  EXPECT_GT(colours.size(), 1u);
  // The status line names the planner's status.
  std::string log;
  for (const auto& c : rrd::chunks_of(doc, "/log")) log += c["columns"].dump();
  EXPECT_NE(log.find("success"), std::string::npos) << log;
}

TEST(PlanCommand, UnwritableRrdIsAnIoError) {
  const CommandResult r = run_command(bin() + " plan indoor --rrd /nonexistent-dir/plan.rrd");
  EXPECT_EQ(r.status, app::kExitIoError) << r.output;
  EXPECT_NE(r.output.find("/nonexistent-dir/plan.rrd"), std::string::npos) << r.output;
}

// Distance from p to the square footprint (half size h, yaw) centred at c [m].
double distance_to_square(Eigen::Vector2d p, Eigen::Vector2d c, double h, double yaw) {
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-yaw) * (p - c);
  const Eigen::Vector2d out = (d.cwiseAbs() - Eigen::Vector2d(h, h)).cwiseMax(0.0);
  return out.norm();
}

TEST(PlanCommand, PlansAroundMeshObstaclesLikeTheSameBox) {
  // A 0.8 m cube (tests/physics/testdata/cube.stl, a unit cube scaled 0.8), turned by 0.3 rad,
  // across the straight line from the start to the goal; once as a mesh, once as a box.
  const auto dir = std::filesystem::temp_directory_path() / "ptnav_plan_mesh_test";
  std::filesystem::create_directories(dir);
  const std::string head = "bounds: {min: [0, -3], max: [10, 3]}\nrobot: {start: [1, 0, 0]}\ngoals: [[9, 0]]\nobstacles:\n";
  const std::string mesh_file = (dir / "mesh.yaml").string(), box_file = (dir / "box.yaml").string();
  {
    std::ofstream(mesh_file) << "name: mesh\n" << head
                             << "  - mesh: {file: tests/physics/testdata/cube.stl, position: [5, 0, 0.4], yaw: 0.3, scale: 0.8}\n";
    std::ofstream(box_file) << "name: box\n" << head << "  - box: {center: [5, 0, 0.4], size: [0.8, 0.8, 0.8], yaw: 0.3}\n";
  }
  nlohmann::json result[2];
  for (int k = 0; k < 2; ++k) {
    const std::string json = (dir / (k == 0 ? "mesh.json" : "box.json")).string();
    const CommandResult r = run_command(bin() + " plan " + (k == 0 ? mesh_file : box_file) + " --json " + json);
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.find("ignored"), std::string::npos) << r.output;  // the old "mesh obstacles ... ignored" warning
    std::ifstream in(json);
    result[k] = nlohmann::json::parse(in);
    ASSERT_TRUE(result[k]["success"].get<bool>());
    EXPECT_EQ(schema_report(load_schema(kPlanSchema), result[k]), "");
  }
  // The path keeps the robot's radius (0.3 m) from the cube at every sample (straight through
  // would touch it), and it is about as long as around the box.
  double closest = 1e9;
  for (const auto& row : result[0]["trajectory"]) {
    closest = std::min(closest, distance_to_square({row[1].get<double>(), row[2].get<double>()}, {5, 0}, 0.4, 0.3));
  }
  EXPECT_GE(closest, 0.3);
  const double lm = result[0]["length_m"].get<double>(), lb = result[1]["length_m"].get<double>();
  EXPECT_GT(lm, 8.0 + 0.05);  // not the straight 8 m
  EXPECT_NEAR(lm, lb, 0.1 * lb);
  // A mesh file that does not exist is an input error naming the obstacle's field.
  const std::string missing = (dir / "missing.yaml").string();
  std::ofstream(missing) << "name: missing\n" << head << "  - mesh: {file: no_such_mesh.stl, position: [5, 0, 0]}\n";
  const CommandResult r = run_command(bin() + " plan " + missing);
  EXPECT_EQ(r.status, app::kExitBadInput) << r.output;
  EXPECT_NE(r.output.find("obstacles[0].mesh.file"), std::string::npos) << r.output;
}

TEST(PlanCommand, RrdOfTheBridgeDrawsTheTerrainCost) {
  // The bridge's planks have steep edges: the terrain cost layer draws them (crimson).
  const auto dir = std::filesystem::temp_directory_path() / "ptnav_plan_test";
  std::filesystem::create_directories(dir);
  const std::string rrd = (dir / "bridge.rrd").string();
  const CommandResult r = run_command(bin() + " plan bridge --rrd " + rrd);
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json doc = rrd::independent_decode(rrd);
  ASSERT_TRUE(doc.contains("messages"));
  int tiles = 0, crimson = 0;
  for (const auto& m : doc["messages"]) {
    if (m["kind"] != "ArrowMsg" || m["chunk"]["entity_path"].get<std::string>().rfind("/world/map/terrain_cost/", 0) != 0) continue;
    ++tiles;
    EXPECT_TRUE(m["is_static"].get<bool>());
    for (const auto& row : m["chunk"]["columns"]["Boxes3D:colors"])
      for (const auto& c : row) crimson += c.get<std::uint32_t>() == 0xC8143CFFu ? 1 : 0;
  }
  EXPECT_GT(tiles, 0);
  EXPECT_GT(crimson, 0);
}

}  // namespace
}  // namespace ptnav::testing
