// Tests `ptnav plan` (app/commands/plan_command.cpp) through the real binary: the JSON result and
// the --rrd recording (read back by the independent decoder, tests/web/rrd_decode.cjs).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/cli.hpp"
#include "tests/app/rerun/independent_decode.hpp"
#include "tests/test_support.hpp"

namespace ptnav::testing {
namespace {

std::string bin() {
  const char* b = std::getenv("PTNAV_BIN");
  return b ? b : "build/release/app/ptnav";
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
    for (const auto& row : c["columns"]["LineStrips3D:colors"]) colours.insert(row.dump());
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

}  // namespace
}  // namespace ptnav::testing
