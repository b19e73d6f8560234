// Tests app/config/scenario_checks.hpp: the rules `scenario check`, `plan` and `run` all apply
// (meshes load; start and goals clear of obstacles), and the scenario's physical ranges.
#include "app/config/scenario_checks.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "app/config/asset_paths.hpp"
#include "app/config/scenario_io.hpp"

namespace ptnav::app {
namespace {

namespace fs = std::filesystem;

// Writes `text` to a scenario file in a fresh temporary directory and returns its path.
std::string write_scenario(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "ptnav_scenario_checks_test";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file.string();
}

LoadError check_error(const std::string& file) {
  try {
    check_scenario_ready(load_scenario(file), file, MappingParams{});
  } catch (const LoadError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a LoadError for " << file;
  return LoadError("", 0, "", "");
}

const char* kHead = "name: t\nbounds: {min: [-5, -5], max: [5, 5]}\nrobot: {start: [0, 0, 0]}\ngoals: [[4, 0]]\n";

TEST(ScenarioChecks, EveryBuiltInScenarioPasses) {
  for (const auto& e : fs::directory_iterator(fs::path(source_path("config/scenarios")))) {
    EXPECT_NO_THROW(check_scenario_ready(load_scenario(e.path().string()), e.path().string(), MappingParams{}))
        << e.path();
  }
}

TEST(ScenarioChecks, StartInsideABoxNamesTheBoxAndItsLine) {
  const std::string file = write_scenario("start_in_box.yaml", std::string(kHead) +
                                                                  "obstacles:\n"
                                                                  "  - cylinder: {center: [3, 3], radius: 0.3, height: 1}\n"
                                                                  "  - box: {center: [0, 0, 0.5], size: [1, 1, 1]}\n");
  const LoadError e = check_error(file);
  EXPECT_EQ(e.file(), file);
  EXPECT_EQ(e.line(), 3);  // robot.start
  EXPECT_EQ(e.key(), "robot.start");
  EXPECT_NE(e.reason().find("obstacles[1] (the box on line 7)"), std::string::npos) << e.what();
}

TEST(ScenarioChecks, GoalTooCloseToACylinderIsRefused) {
  const std::string file = write_scenario("goal_at_cylinder.yaml", std::string(kHead) +
                                                                      "obstacles:\n"
                                                                      "  - cylinder: {center: [4.2, 0], radius: 0.1, height: 1}\n");
  const LoadError e = check_error(file);
  EXPECT_EQ(e.key(), "goals[0]");
  EXPECT_EQ(e.line(), 4);
  EXPECT_NE(e.reason().find("obstacles[0] (the cylinder on line 6)"), std::string::npos) << e.what();
}

TEST(ScenarioChecks, MeshErrorsNameTheScenarioFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "ptnav_scenario_checks_test";
  fs::create_directories(dir / "a_directory.obj");
  std::ofstream(dir / "not_a_mesh.obj") << "this is not a mesh\n\x01\x02\x03";
  for (const std::string& mesh : {std::string("no_such_mesh.obj"), std::string("a_directory.obj"),
                                  std::string("not_a_mesh.obj")}) {
    const std::string file = write_scenario("mesh_" + mesh + ".yaml",
                                            std::string(kHead) + "obstacles:\n  - mesh: {file: " + mesh +
                                                ", position: [3, 3, 0]}\n");
    const LoadError e = check_error(file);
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), 6) << e.what();
    EXPECT_EQ(e.key(), "obstacles[0].mesh.file");
    EXPECT_NE(e.reason().find(mesh), std::string::npos) << e.what();
  }
}

TEST(ScenarioRanges, AbsurdPhysicalValuesAreRejectedWithTheirRange) {
  // A rough amplitude of 1e30 m used to load and then make `plan` report the start "in collision".
  try {
    (void)parse_scenario(std::string(kHead) + "terrain:\n  - rough: {min: [0, 0], max: [1, 1], amplitude: 1e30, wavelength: 0.5}\n",
                         "r.yaml");
    FAIL() << "amplitude 1e30 accepted";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_EQ(e.key(), "terrain[0].rough.amplitude");
    EXPECT_NE(e.reason().find("must be in [0, 2] m"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_scenario("name: t\nbounds: {min: [0, 0], max: [1e6, 1]}\n", "b.yaml"), LoadError);
  EXPECT_THROW((void)parse_scenario(std::string(kHead) + "obstacles:\n  - box: {center: [1, 1, 0], size: [1, 1e9, 1]}\n", "b.yaml"), LoadError);
  EXPECT_THROW((void)parse_scenario(std::string(kHead) + "disturbances:\n  - kick: {time: 1, impulse: [1e5, 0, 0]}\n", "k.yaml"), LoadError);
}

}  // namespace
}  // namespace ptnav::app
