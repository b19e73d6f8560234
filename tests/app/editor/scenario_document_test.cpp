// The live scenario document: operations, ids, validation by the scenario reader's rules,
// undo/redo, save/load and the save/load path rules.
#include "app/editor/scenario_document.hpp"

#include <filesystem>
#include <fstream>
#include <random>

#include <fmt/format.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/config/asset_paths.hpp"
#include "app/config/scenario_io.hpp"

namespace ptnav::app::editor {
namespace {

namespace fs = std::filesystem;
using net::parse_edit_message;

// Applies a message given as JSON text (which must parse).
EditResult run_op(ScenarioDocument* doc, const std::string& text) {
  const net::ParseResult p = parse_edit_message(text);
  EXPECT_EQ(p.status, net::ParseStatus::kOk) << text << ": " << p.error;
  return doc->apply(p.message);
}

fs::path temp_folder(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ptnav_editor_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

ScenarioDocument indoor() { return ScenarioDocument::open(source_path("config/scenarios/indoor.yaml")); }

TEST(ScenarioDocument, LoadedItemsGetStableIds) {
  ScenarioDocument doc = indoor();
  ASSERT_EQ(doc.ids().goals.size(), 4u);
  EXPECT_EQ(doc.ids().goals[0], "goal-1");
  EXPECT_EQ(doc.ids().obstacles[0], "box-5");
  const std::string cylinder = doc.ids().obstacles[11];
  EXPECT_EQ(cylinder.rfind("cylinder-", 0), 0u);
  // removing an earlier item leaves the others' ids alone
  ASSERT_TRUE(run_op(&doc, R"({"v":1,"op":"remove","id":"box-5"})").changed);
  EXPECT_EQ(doc.ids().obstacles[10], cylinder);
  const nlohmann::json j = doc.to_json();
  EXPECT_EQ(j["scenario"]["obstacles"][10]["id"], cylinder);
  EXPECT_TRUE(j["scenario"]["obstacles"][10].contains("cylinder"));
  EXPECT_EQ(j["scenario"]["goals"][0]["id"], "goal-1");
  EXPECT_EQ(j["scenario"]["goals"][0]["position"], nlohmann::json::array({8.0, -8.0}));
}

TEST(ScenarioDocument, AddMoveRotateUpdateRemoveEachBumpTheRevision) {
  ScenarioDocument doc = ScenarioDocument::empty(temp_folder("ops").string());
  EXPECT_EQ(doc.revision(), 0);
  EditResult r = run_op(&doc, R"({"v":1,"op":"add","kind":"box","value":{"center":[1,2,0.5],"size":[1,1,1]}})");
  ASSERT_EQ(r.status, EditStatus::kOk) << r.error;
  EXPECT_EQ(r.revision, 1);
  const std::string box = r.id;
  EXPECT_EQ(box.rfind("box-", 0), 0u);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"move","id":")" + box + R"(","position":[3,-4]})").revision, 2);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"rotate","id":")" + box + R"(","yaw":0.5})").revision, 3);
  const auto& b = std::get<BoxObstacle>(doc.scenario().obstacles[0]);
  EXPECT_EQ(b.center, Eigen::Vector3d(3, -4, 0.5));
  EXPECT_EQ(b.yaw, 0.5);
  r = run_op(&doc, R"({"v":1,"op":"update","id":")" + box + R"(","value":{"center":[0,0,1],"size":[2,1,2],"yaw":0}})");
  ASSERT_EQ(r.status, EditStatus::kOk) << r.error;
  EXPECT_EQ(std::get<BoxObstacle>(doc.scenario().obstacles[0]).size, Eigen::Vector3d(2, 1, 2));
  r = run_op(&doc, R"({"v":1,"op":"add","kind":"goal","value":{"position":[5,5],"yaw":1.0}})");
  ASSERT_EQ(r.status, EditStatus::kOk) << r.error;
  EXPECT_EQ(*doc.scenario().goals[0].yaw, 1.0);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"add","kind":"goal","value":[6,6]})").status, EditStatus::kOk);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"reorder_goal","id":")" + doc.ids().goals[1] + R"(","index":0})").status,
            EditStatus::kOk);
  EXPECT_EQ(doc.scenario().goals[0].position, Eigen::Vector2d(6, 6));
  for (const char* add : {R"({"v":1,"op":"add","kind":"cylinder","value":{"center":[-3,3],"radius":0.3,"height":1}})",
                          R"({"v":1,"op":"add","kind":"ramp","value":{"start":[0,5],"end":[2,5],"width":1,"height":0.2}})",
                          R"({"v":1,"op":"add","kind":"plank","value":{"start":[0,7],"end":[3,7],"width":0.4,"height":0.3}})",
                          R"({"v":1,"op":"add","kind":"rough","value":{"min":[-5,-5],"max":[-4,-4],"amplitude":0.02,"wavelength":0.5}})",
                          R"({"v":1,"op":"add","kind":"kick","value":{"time":2,"impulse":[0,10,0]}})",
                          R"({"v":1,"op":"add","kind":"drag","value":{"start":1,"end":2,"force":[5,0,0]}})",
                          R"({"v":1,"op":"add","kind":"mesh","value":{"file":"assets/meshes/rock.obj","position":[2,-6,0]}})"}) {
    r = run_op(&doc, add);
    EXPECT_EQ(r.status, EditStatus::kOk) << add << ": " << r.error;
  }
  // a plank rotated about its middle keeps its length
  const std::string plank = doc.ids().terrain[1];
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"rotate","id":")" + plank + R"(","yaw":1.5707963267948966})").status, EditStatus::kOk);
  const auto& p = std::get<Plank>(doc.scenario().terrain[1]);
  EXPECT_NEAR((p.end - p.start).norm(), 3.0, 1e-12);
  EXPECT_NEAR(p.start.x(), 1.5, 1e-12);
  const std::int64_t before = doc.revision();
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"remove","id":")" + box + "\"}").revision, before + 1);
  EXPECT_TRUE(doc.scenario().obstacles.size() == 2u);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"set_start","pose":[-1,-1,0.3]})").status, EditStatus::kOk);
  EXPECT_EQ(doc.scenario().robot.start, Eigen::Vector3d(-1, -1, 0.3));
}

struct Rejected {
  const char* text;
  EditStatus status;
  const char* error;  // a part of the error message
};

class ScenarioDocumentRejects : public ::testing::TestWithParam<Rejected> {};

TEST_P(ScenarioDocumentRejects, ChangesNothing) {
  ScenarioDocument doc = indoor();
  const std::string yaml = scenario_to_yaml(doc.scenario());
  const EditResult r = run_op(&doc, GetParam().text);
  EXPECT_EQ(r.status, GetParam().status) << r.error;
  EXPECT_NE(r.error.find(GetParam().error), std::string::npos) << "error: " << r.error;
  EXPECT_EQ(r.revision, 0);
  EXPECT_EQ(doc.revision(), 0);
  EXPECT_EQ(scenario_to_yaml(doc.scenario()), yaml);
  EXPECT_FALSE(doc.dirty());
}

INSTANTIATE_TEST_SUITE_P(
    Edits, ScenarioDocumentRejects,
    ::testing::Values(
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5],"size":[-1,1,1]}})", EditStatus::kBadRequest, "box.size: must be in (0"},
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5],"size":[0,1,1]}})", EditStatus::kBadRequest, "box.size"},
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[30,1,0.5],"size":[1,1,1]}})", EditStatus::kBadRequest, "outside the bounds"},
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5]}})", EditStatus::kBadRequest, "value.box.size"},
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,0.5],"size":[1,1,1],"colour":2}})", EditStatus::kBadRequest, "colour"},
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[1,1,"a"],"size":[1,1,1]}})", EditStatus::kBadRequest, "value.box.center"},
        Rejected{R"({"v":1,"op":"add","kind":"box","value":{"center":[8,-8,0.5],"size":[1,1,1]}})", EditStatus::kBadRequest, "goals[0] (id goal-1): the goal is in collision with obstacles"},
        Rejected{R"({"v":1,"op":"add","kind":"goal","value":[-6.5,-4.0]})", EditStatus::kBadRequest, "the goal is in collision with obstacles[6]"},
        Rejected{R"({"v":1,"op":"add","kind":"goal","value":[11,0]})", EditStatus::kBadRequest, "outside the bounds"},
        Rejected{R"({"v":1,"op":"add","kind":"goal","value":{"position":[1,1],"height":2}})", EditStatus::kBadRequest, "value.height"},
        Rejected{R"({"v":1,"op":"add","kind":"cylinder","value":{"center":[1,1],"radius":-0.3,"height":1}})", EditStatus::kBadRequest, "cylinder.radius"},
        Rejected{R"({"v":1,"op":"add","kind":"drag","value":{"start":2,"end":1,"force":[1,0,0]}})", EditStatus::kBadRequest, "drag.end"},
        Rejected{R"({"v":1,"op":"add","kind":"ramp","value":{"start":[1,1],"end":[1,1],"width":1,"height":0.2}})", EditStatus::kBadRequest, "ramp"},
        Rejected{R"({"v":1,"op":"move","id":"box-404","position":[1,1]})", EditStatus::kNotFound, "id: no item 'box-404'"},
        Rejected{R"({"v":1,"op":"move","id":"goal-1","position":[-6.5,-4.0]})", EditStatus::kBadRequest, "the goal is in collision with obstacles"},
        Rejected{R"({"v":1,"op":"move","id":"box-5","position":[50,0]})", EditStatus::kBadRequest, "obstacles[0] (id box-5).box.center: outside the bounds"},
        Rejected{R"({"v":1,"op":"rotate","id":"cylinder-16","yaw":1})", EditStatus::kBadRequest, "has no yaw"},
        Rejected{R"({"v":1,"op":"update","id":"box-5","value":{"center":[0,-9.9,0.5],"size":[20,0.2,-1],"yaw":0}})", EditStatus::kBadRequest, "box.size"},
        Rejected{R"({"v":1,"op":"set_start","pose":[20,0,0]})", EditStatus::kBadRequest, "robot.start: outside the bounds"},
        Rejected{R"({"v":1,"op":"reorder_goal","id":"goal-1","index":9})", EditStatus::kBadRequest, "index"},
        Rejected{R"({"v":1,"op":"reorder_goal","id":"box-5","index":0})", EditStatus::kBadRequest, "not a goal"},
        Rejected{R"({"v":1,"op":"undo"})", EditStatus::kConflict, "nothing to undo"},
        Rejected{R"({"v":1,"op":"redo"})", EditStatus::kConflict, "nothing to redo"},
        Rejected{R"({"v":1,"op":"save","path":"../escape.yaml"})", EditStatus::kForbidden, "outside the scenario's folder"},
        Rejected{R"({"v":1,"op":"save","path":"/tmp/abs.yaml"})", EditStatus::kForbidden, "must be relative"},
        Rejected{R"({"v":1,"op":"save","path":"a/../../b.yaml"})", EditStatus::kForbidden, "outside"},
        Rejected{R"({"v":1,"op":"save","path":"notes.txt"})", EditStatus::kBadRequest, ".yaml"},
        Rejected{R"({"v":1,"op":"load","path":"../../CMakeLists.yaml"})", EditStatus::kForbidden, "outside"},
        Rejected{R"({"v":1,"op":"load","path":"missing.yaml"})", EditStatus::kBadRequest, "no such file"}));

TEST(ScenarioDocument, AnObstacleMayNotLandOnTheRunningRobot) {
  ScenarioDocument doc = indoor();
  doc.set_robot(Eigen::Vector2d(-5, -8), 0.35);
  EditResult r = run_op(&doc, R"({"v":1,"op":"add","kind":"box","value":{"center":[-5.2,-8,0.5],"size":[0.5,0.5,1]}})");
  EXPECT_EQ(r.status, EditStatus::kConflict);
  EXPECT_NE(r.error.find("on the robot"), std::string::npos) << r.error;
  EXPECT_EQ(doc.revision(), 0);
  // elsewhere is fine, and the walls the robot may brush do not block other edits
  r = run_op(&doc, R"({"v":1,"op":"add","kind":"box","value":{"center":[-3,-8,0.5],"size":[0.5,0.5,1]}})");
  EXPECT_EQ(r.status, EditStatus::kOk) << r.error;
  doc.set_robot(std::nullopt, 0.0);
  r = run_op(&doc, R"({"v":1,"op":"add","kind":"box","value":{"center":[-5.2,-8,0.5],"size":[0.5,0.5,1]}})");
  EXPECT_EQ(r.status, EditStatus::kOk) << r.error;
}

// Property: N seeded random edits, then N undos, give the canonical YAML back; N redos restore
// the edited one. Over several seeds, with a depth beyond 50.
TEST(ScenarioDocument, UndoRedoRestoresExactlyOverRandomEdits) {
  for (std::uint32_t seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> xy(-9.0, 9.0), size(0.1, 1.5), yaw(-3.0, 3.0);
    ScenarioDocument doc = indoor();
    const std::string original = scenario_to_yaml(doc.scenario());
    int accepted = 0;
    const int n = 60 + static_cast<int>(seed);
    while (accepted < n) {
      const auto& ids = doc.ids();
      std::vector<std::string> all;
      for (const auto* v : {&ids.goals, &ids.obstacles, &ids.terrain}) all.insert(all.end(), v->begin(), v->end());
      const std::string id = all.empty() ? "" : all[rng() % all.size()];
      std::string msg;
      switch (rng() % 6) {
        case 0: msg = fmt::format(R"({{"v":1,"op":"add","kind":"box","value":{{"center":[{},{},0.4],"size":[{},{},0.8],"yaw":{}}}}})", xy(rng), xy(rng), size(rng), size(rng), yaw(rng)); break;
        case 1: msg = fmt::format(R"({{"v":1,"op":"add","kind":"goal","value":[{},{}]}})", xy(rng), xy(rng)); break;
        case 2: msg = fmt::format(R"({{"v":1,"op":"move","id":"{}","position":[{},{}]}})", id, xy(rng), xy(rng)); break;
        case 3: msg = fmt::format(R"({{"v":1,"op":"rotate","id":"{}","yaw":{}}})", id, yaw(rng)); break;
        case 4: msg = fmt::format(R"({{"v":1,"op":"remove","id":"{}"}})", id); break;
        default: msg = fmt::format(R"({{"v":1,"op":"set_start","pose":[{},{},{}]}})", xy(rng), xy(rng), yaw(rng)); break;
      }
      const net::ParseResult p = parse_edit_message(msg);
      ASSERT_EQ(p.status, net::ParseStatus::kOk) << msg;
      const std::int64_t rev = doc.revision();
      const EditResult r = doc.apply(p.message);
      if (r.status == EditStatus::kOk) ++accepted;
      else EXPECT_EQ(doc.revision(), rev);
    }
    const std::string edited = scenario_to_yaml(doc.scenario());
    const nlohmann::json edited_json = doc.to_json()["scenario"];
    ASSERT_NE(edited, original);
    for (int i = 0; i < n; ++i) ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"undo"})").status, EditStatus::kOk) << i;
    EXPECT_EQ(scenario_to_yaml(doc.scenario()), original) << "seed " << seed;
    EXPECT_FALSE(doc.dirty());
    EXPECT_EQ(run_op(&doc, R"({"v":1,"op":"undo"})").status, EditStatus::kConflict);
    for (int i = 0; i < n; ++i) ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"redo"})").status, EditStatus::kOk) << i;
    EXPECT_EQ(scenario_to_yaml(doc.scenario()), edited) << "seed " << seed;
    EXPECT_EQ(doc.to_json()["scenario"], edited_json) << "ids restored too";
  }
}

TEST(ScenarioDocument, SaveLoadRoundTripsAndClearsDirty) {
  const fs::path dir = temp_folder("save");
  ScenarioDocument doc = ScenarioDocument::empty(dir.string());
  EXPECT_EQ(run_op(&doc, R"({"v":1,"op":"save"})").status, EditStatus::kBadRequest);  // no file yet
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"add","kind":"box","value":{"center":[1,2,0.5],"size":[1,1,1],"yaw":0.25}})").status, EditStatus::kOk);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"add","kind":"goal","value":[5,5,1.5]})").status, EditStatus::kOk);
  EXPECT_TRUE(doc.dirty());
  EditResult r = run_op(&doc, R"({"v":1,"op":"save","path":"sub/../mine.yaml"})");
  ASSERT_EQ(r.status, EditStatus::kOk) << r.error;
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(r.revision, 2);
  const Scenario saved = load_scenario((dir / "mine.yaml").string());
  EXPECT_EQ(saved, doc.scenario());
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"new"})").status, EditStatus::kOk);
  EXPECT_TRUE(doc.scenario().obstacles.empty());
  r = run_op(&doc, R"({"v":1,"op":"load","path":"mine.yaml"})");
  ASSERT_EQ(r.status, EditStatus::kOk) << r.error;
  EXPECT_EQ(doc.scenario(), saved);
  EXPECT_FALSE(doc.dirty());
  // an edit and a plain save go back to the same file
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"move","id":")" + doc.ids().obstacles[0] + R"(","position":[2,2]})").status, EditStatus::kOk);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"save"})").status, EditStatus::kOk);
  EXPECT_EQ(load_scenario((dir / "mine.yaml").string()), doc.scenario());
  // a refused save leaves the file as it was
  const std::string before = scenario_to_yaml(load_scenario((dir / "mine.yaml").string()));
  EXPECT_EQ(run_op(&doc, R"({"v":1,"op":"save","path":"../mine.yaml"})").status, EditStatus::kForbidden);
  EXPECT_FALSE(fs::exists(dir.parent_path() / "mine.yaml"));
  EXPECT_EQ(scenario_to_yaml(load_scenario((dir / "mine.yaml").string())), before);
}

// A file changed on disk by another program while it is open in the editor: a plain save would
// silently throw that change away, so it is refused (409, naming the file, nothing written);
// saving elsewhere, loading again or a forced save are the ways on.
TEST(ScenarioDocument, AFileChangedOnDiskIsNotOverwrittenBySave) {
  const fs::path dir = temp_folder("external");
  const fs::path file = dir / "s.yaml";
  fs::copy_file(source_path("config/scenarios/indoor.yaml"), file);
  ScenarioDocument doc = ScenarioDocument::open(file.string());
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"set_start","pose":[0.5,0.5,0]})").status, EditStatus::kOk);
  // unchanged on disk: a plain save works
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"save"})").status, EditStatus::kOk);
  // another program rewrites the file
  Scenario theirs = load_scenario(file.string());
  theirs.name = "changed by someone else";
  save_scenario(theirs, file.string());
  const std::string on_disk = scenario_to_yaml(load_scenario(file.string()));
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"set_start","pose":[1.0,0.5,0]})").status, EditStatus::kOk);
  const std::int64_t revision = doc.revision();
  EditResult r = run_op(&doc, R"({"v":1,"op":"save"})");
  EXPECT_EQ(r.status, EditStatus::kConflict);
  EXPECT_NE(r.error.find("changed on disk"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find(file.string()), std::string::npos) << r.error;
  EXPECT_EQ(r.revision, revision);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(scenario_to_yaml(load_scenario(file.string())), on_disk);  // their change is intact
  // saving to another file is fine, and so is a save that says so
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"save","path":"mine.yaml"})").status, EditStatus::kOk);
  EXPECT_EQ(load_scenario((dir / "mine.yaml").string()), doc.scenario());
  EXPECT_EQ(scenario_to_yaml(load_scenario(file.string())), on_disk);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"load","path":"s.yaml"})").status, EditStatus::kOk);
  EXPECT_EQ(doc.scenario().name, "changed by someone else");
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"set_start","pose":[2.0,0.5,0]})").status, EditStatus::kOk);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"save"})").status, EditStatus::kOk);  // read again: no conflict
  save_scenario(theirs, file.string());
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"save","force":true})").status, EditStatus::kOk);
  EXPECT_EQ(load_scenario(file.string()), doc.scenario());
  EXPECT_EQ(net::parse_edit_message(R"({"v":1,"op":"save","force":1})").status, net::ParseStatus::kBadField);
}

// The shipped scenarios open as copies: Save needs a file name, and never writes the built-in.
TEST(ScenarioDocument, ABuiltInScenarioIsEditedAsACopy) {
  const std::string builtin = source_path("config/scenarios/indoor.yaml");
  ASSERT_TRUE(is_builtin_scenario(builtin));
  const fs::path dir = temp_folder("copy");
  EXPECT_FALSE(is_builtin_scenario((dir / "indoor.yaml").string()));
  const std::string before = scenario_to_yaml(load_scenario(builtin));
  ScenarioDocument doc = ScenarioDocument::open_copy(builtin, dir.string());
  EXPECT_EQ(doc.scenario(), load_scenario(builtin));
  EXPECT_TRUE(doc.path().empty());
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"set_start","pose":[0.5,0.5,0]})").status, EditStatus::kOk);
  EXPECT_EQ(run_op(&doc, R"({"v":1,"op":"save"})").status, EditStatus::kBadRequest);
  ASSERT_EQ(run_op(&doc, R"({"v":1,"op":"save","path":"indoor.yaml"})").status, EditStatus::kOk);
  EXPECT_EQ(load_scenario((dir / "indoor.yaml").string()), doc.scenario());
  EXPECT_EQ(scenario_to_yaml(load_scenario(builtin)), before);
}

TEST(ScenarioDocument, ASymlinkOutOfTheFolderIsRefused) {
  const fs::path dir = temp_folder("link");
  const fs::path outside = temp_folder("link_outside");
  fs::create_directory_symlink(outside, dir / "out");
  ScenarioDocument doc = ScenarioDocument::empty(dir.string());
  EXPECT_EQ(run_op(&doc, R"({"v":1,"op":"save","path":"out/x.yaml"})").status, EditStatus::kForbidden);
  EXPECT_FALSE(fs::exists(outside / "x.yaml"));
}

TEST(ScenarioDocument, UndoDepthIsBounded) {
  ScenarioDocument doc = ScenarioDocument::empty(temp_folder("depth").string());
  for (std::size_t i = 0; i < kUndoDepth + 20; ++i) {
    ASSERT_EQ(run_op(&doc, fmt::format(R"({{"v":1,"op":"set_start","pose":[{},0,0]}})", 0.01 * static_cast<double>(i))).status, EditStatus::kOk);
  }
  EXPECT_EQ(doc.undo_depth(), kUndoDepth);
}

}  // namespace
}  // namespace ptnav::app::editor
