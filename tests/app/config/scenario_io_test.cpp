// Tests app/config/scenario_io.hpp: strict loading with file/line/field errors, lossless round trips.
#include "app/config/scenario_io.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace ptnav::app {
namespace {

const char* kFull = R"(name: indoor-cluttered
description: free text
bounds: {min: [-10, -10], max: [10, 10]}
robot: {start: [0.0, 0.0, 0.0]}
goals: [[8.0, 8.0], [8.0, -8.0, 1.57]]
obstacles:
  - box: {center: [2, 1, 0.5], size: [1, 1, 1], yaw: 0.3}
  - cylinder: {center: [4, -2], radius: 0.3, height: 1.5}
  - mesh: {file: assets/meshes/tree.obj, position: [1, 2, 0], yaw: 0, scale: 1}
terrain:
  - ramp: {start: [1, 1], end: [2, 1], width: 1.0, height: 0.3}
  - plank: {start: [2, 1], end: [5, 1], width: 0.35, height: 0.3}
  - rough: {min: [-5, -5], max: [-1, -1], amplitude: 0.04, wavelength: 0.5, seed: 1}
disturbances:
  - kick: {time: 5.0, impulse: [0, 25, 0]}
  - drag: {start: 8.0, end: 10.0, force: [-40, 0, 0]}
)";

// Expects parsing to fail with exactly this line and key, and a reason containing `reason`.
void expect_error(const std::string& text, int line, const std::string& key, const std::string& reason) {
  try {
    (void)parse_scenario(text, "s.yaml");
    FAIL() << "expected a LoadError for " << key;
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "s.yaml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
  }
}

TEST(ScenarioIo, ReadsTheDocumentedSchema) {
  const Scenario s = parse_scenario(kFull, "s.yaml");
  EXPECT_EQ(s.name, "indoor-cluttered");
  ASSERT_EQ(s.goals.size(), 2u);
  EXPECT_FALSE(s.goals[0].yaw.has_value());
  EXPECT_DOUBLE_EQ(*s.goals[1].yaw, 1.57);
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_DOUBLE_EQ(std::get<BoxObstacle>(s.obstacles[0]).yaw, 0.3);
  EXPECT_DOUBLE_EQ(std::get<CylinderObstacle>(s.obstacles[1]).radius, 0.3);
  EXPECT_EQ(std::get<MeshObstacle>(s.obstacles[2]).file, "assets/meshes/tree.obj");
  ASSERT_EQ(s.terrain.size(), 3u);
  EXPECT_EQ(std::get<Rough>(s.terrain[2]).seed, 1u);
  ASSERT_EQ(s.disturbances.size(), 2u);
  EXPECT_DOUBLE_EQ(std::get<Drag>(s.disturbances[1]).force.x(), -40.0);
}

TEST(ScenarioIo, SaveThenLoadIsIdentical) {
  const Scenario s = parse_scenario(kFull, "s.yaml");
  const std::string text = scenario_to_yaml(s);
  const Scenario again = parse_scenario(text, "saved.yaml");
  EXPECT_EQ(s, again);
  EXPECT_EQ(text, scenario_to_yaml(again));  // the canonical form is a fixed point
}

TEST(ScenarioIo, RoundTripsEveryBuiltInScenarioExactly) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator("config/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const Scenario s = load_scenario(e.path().string());
    const auto tmp = std::filesystem::temp_directory_path() / ("ptnav_rt_" + e.path().filename().string());
    save_scenario(s, tmp.string());
    EXPECT_EQ(load_scenario(tmp.string()), s);
    std::filesystem::remove(tmp);
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(ScenarioIo, BadInputNamesFileLineAndField) {
  expect_error("description: x\n", 1, "name", "missing");
  expect_error("name: a\nbounds: {min: [0, 0], max: [1, 1]}\ncolour: red\n", 3, "colour", "unknown key");
  expect_error("name: a\nobstacles:\n  - box: {center: [1, 1, 0.5], size: [1, x, 1]}\n", 3,
               "obstacles[0].box.size[1]", "expected a number");
  expect_error("name: a\nobstacles:\n  - box: {center: [1, 1, 0.5], size: [1, 1]}\n", 3, "obstacles[0].box.size",
               "expected a list of 3 numbers");
  expect_error("name: a\nobstacles:\n  - box: {center: [1, 1, 0.5]}\n", 3, "obstacles[0].box.size", "missing");
  expect_error("name: a\nobstacles:\n  - box: {center: [1, 1, .nan], size: [1, 1, 1]}\n", 3,
               "obstacles[0].box.center[2]", "must be finite");
  expect_error("name: a\nobstacles:\n  - sphere: {center: [1, 1, 1]}\n", 3, "obstacles[0]", "unknown obstacle kind");
  expect_error("name: a\nobstacles:\n  - cylinder: {center: [1, 1], radius: 0.3, height: 1, hue: 2}\n", 3,
               "obstacles[0].cylinder.hue", "unknown key");
  expect_error("name: a\ngoals: [[1, 1], [30, 1]]\n", 2, "goals[1]", "outside the bounds");
  expect_error("name: a\nterrain:\n  - ramp: {start: [0, 0], end: [1, 0], width: -1, height: 0.3}\n", 3,
               "terrain[0].ramp.width", "must be in (0, 100] m, got -1");
  expect_error("name: a\ndisturbances:\n  - kick: {time: 1, impulse: [0, 1]}\n", 3, "disturbances[0].kick.impulse",
               "expected a list of 3 numbers");
  expect_error("name: a\nrobot: {start: [0, 0]}\n", 2, "robot.start", "expected a list of 3 numbers");
  expect_error("name: [a\n", 2, "", "YAML syntax error");
}

TEST(ScenarioIo, MissingFileIsAClearError) {
  try {
    (void)load_scenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/x.yaml");
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos);
  }
}

TEST(ScenarioIo, FailedSaveKeepsThePreviousFile) {
  const auto dir = std::filesystem::temp_directory_path() / "ptnav_save_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / "s.yaml";
  const Scenario s = parse_scenario(kFull, "s.yaml");
  save_scenario(s, path.string());
  // Make the rename fail by putting a directory where the temp file must go.
  std::filesystem::create_directories(path.string() + ".tmp");
  Scenario changed = s;
  changed.name = "changed";
  EXPECT_THROW(save_scenario(changed, path.string()), std::runtime_error);
  EXPECT_EQ(load_scenario(path.string()), s);
  std::filesystem::remove_all(dir);
}

TEST(ScenarioIo, ResolvesBuiltInNames) {
  EXPECT_NE(resolve_scenario_path("indoor").find("config/scenarios/indoor.yaml"), std::string::npos);
  EXPECT_THROW((void)resolve_scenario_path("no-such-scenario"), LoadError);
}

}  // namespace
}  // namespace ptnav::app
