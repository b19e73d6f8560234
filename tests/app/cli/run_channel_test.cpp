// Tests app/cli/run_channel.hpp end to end (label integration): `ptnav run --edit` on the
// simulated A1 (Bullet, --fast, exact map). An obstacle added on the path while the robot walks
// (through the editor session, as the page's POST /api/edit does) reaches the Bullet world, the
// LiDAR twin and the exact map at a tick boundary; the planner replans around it and the robot
// reaches the goal without touching it; the report lists the edit with its time and replan time.
// An obstacle dropped on the robot is refused.
#include "app/cli/run_channel.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "app/cli/cli.hpp"
#include "app/cli/nav_session.hpp"
#include "app/editor/edit_session.hpp"
#include "app/nav/nav_step.hpp"
#include "tests/json_schema.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

// A straight 6 m walk in an empty room.
constexpr const char* kCorridor = R"(name: straight
description: "a straight walk; the test drops a box on the way"
bounds: {min: [-2, -3], max: [8, 3]}
robot: {start: [0.0, 0.0, 0.0]}
goals: [[6.0, 0.0]]
obstacles: []
terrain: []
)";

net::EditMessage message(const std::string& text) {
  const net::ParseResult p = net::parse_edit_message(text);
  EXPECT_EQ(p.status, net::ParseStatus::kOk) << p.error;
  return p.message;
}

TEST(RunEdit, AnObstacleAddedOnThePathMakesTheRobotReplanAndStillArrive) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ptnav_run_edit_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "straight.yaml").string();
  std::ofstream(file) << kCorridor;

  RunRequest r;
  r.scenario = file;
  r.fast = true;
  r.map = "exact";
  r.edit = true;
  r.sinks.serve = true;
  r.sinks.port = 0;
  r.sinks.linger_s = 0.0;
  r.timeout_s = 60.0;
  std::optional<net::ControlReply> on_robot, on_path;
  double x_at_edit = 0.0, t_at_edit = 0.0;
  r.on_channel = [&](RunChannel& channel) {
    ASSERT_TRUE(channel.editing());
    editor::EditSession* session = channel.session();
    channel.add_tick_action([&, session](double t, NavStep* step) {
      if (on_path || t < 3.0 || step->result().trajectory.empty()) return;
      const Eigen::Vector3d p = step->result().trajectory.back().p_W;
      // a box where the robot stands is refused (409), the run does not see it
      on_robot = session->handle(message(fmt::format(
          R"({{"v":1,"op":"add","kind":"box","value":{{"center":[{:.3f},{:.3f},0.4],"size":[0.4,0.4,0.8]}}}})", p.x(), p.y())));
      // a wall across the straight line 1.5 m ahead, leaving room on both sides
      x_at_edit = p.x();
      t_at_edit = t;
      on_path = session->handle(message(fmt::format(
          R"({{"v":1,"op":"add","kind":"box","value":{{"center":[{:.3f},0,0.4],"size":[0.3,1.6,0.8]}}}})", p.x() + 1.5)));
    });
  };
  const RunOutput out = run_navigation(r, load_app_config(default_config_path()));
  const RunResult& res = out.result;
  for (const std::string& e : res.events) std::printf("        %s\n", e.c_str());

  // the refused box and the accepted one
  ASSERT_TRUE(on_robot && on_path);
  EXPECT_EQ(on_robot->http_status, 409) << on_robot->answer.dump();
  EXPECT_NE(on_robot->answer.value("error", "").find("on the robot"), std::string::npos) << on_robot->answer.dump();
  ASSERT_EQ(on_path->http_status, 200) << on_path->answer.dump();
  EXPECT_GT(x_at_edit, 0.3);  // the robot was walking

  // arrived, without touching the box
  EXPECT_EQ(res.outcome, RunOutcome::kAllGoalsReached) << res.reason;
  EXPECT_EQ(res.collisions, 0);
  EXPECT_EQ(res.falls, 0);
  EXPECT_GE(res.replans, 2);
  // it went round: somewhere beside the wall's line while passing it
  double max_offset = 0.0;
  for (const PoseSample& s : res.trajectory)
    if (std::abs(s.p_W.x() - (x_at_edit + 1.5)) < 0.3) max_offset = std::max(max_offset, std::abs(s.p_W.y()));
  EXPECT_GT(max_offset, 0.8 + 0.15) << "the trunk passed the 1.6 m wall's line within its half-width";

  // the report lists the edit, with the replan after it
  ASSERT_EQ(res.edits.size(), 1u);
  const EditEvent& e = res.edits[0];
  EXPECT_EQ(e.op, "add");
  EXPECT_EQ(e.revision, 1);
  EXPECT_NEAR(e.t, t_at_edit, 1e-9);
  EXPECT_NE(e.effect.find("1 body"), std::string::npos) << e.effect;
  ASSERT_TRUE(e.replan_t);
  EXPECT_GE(*e.replan_t, e.t);
  EXPECT_LT(*e.replan_t - e.t, 1.0);
  std::printf("[ edit ] %s at t=%.3f s (robot at x=%.2f): %s; replanned at t=%.3f s (+%.3f s sim)\n", e.id.c_str(), e.t,
              x_at_edit, e.effect.c_str(), *e.replan_t, *e.replan_t - e.t);
  ASSERT_EQ(out.report["edits"].size(), 1u);
  EXPECT_EQ(out.report["edits"][0]["id"], e.id);
  EXPECT_EQ(testing::schema_report(testing::load_schema("app/nav/run_report.schema.json"), out.report), "");
  std::filesystem::remove_all(dir);
}

// A supervised run (its page served, no --edit) takes goals from the page's goal tool while the
// robot walks, and refuses every other edit with the reason.
TEST(RunEdit, ASupervisedRunTakesGoalsFromThePageAndRefusesTheRest) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("ptnav_run_goals_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "straight.yaml").string();
  std::ofstream(file) << kCorridor;

  RunRequest r;
  r.scenario = file;
  r.fast = true;
  r.map = "exact";
  r.sinks.serve = true;  // the page: supervision, and with it the goal tool
  r.sinks.port = 0;
  r.sinks.linger_s = 0.0;
  r.timeout_s = 90.0;
  std::optional<net::ControlReply> box, start, goal, move_box, load;
  std::vector<std::string> goal_ids;
  r.on_channel = [&](RunChannel& channel) {
    ASSERT_TRUE(channel.editing());
    editor::EditSession* session = channel.session();
    RunChannel* ch = &channel;  // what the page's messages reach
    channel.add_tick_action([&, session, ch](double t, NavStep*) {
      if (goal || t < 2.0) return;
      box = ch->handle(message(R"({"v":1,"op":"add","kind":"box","value":{"center":[3,0,0.4],"size":[0.3,1.6,0.8]}})"));
      start = ch->handle(message(R"({"v":1,"op":"set_start","pose":[1,1,0]})"));
      load = ch->handle(message(R"({"v":1,"op":"load","path":"straight.yaml"})"));
      // the goal tool's click: a second goal, beside the course
      goal = ch->handle(message(R"({"v":1,"op":"add","kind":"goal","value":[4.0,1.5]})"));
      move_box = ch->handle(message(R"({"v":1,"op":"move","id":"box-1","position":[3,0]})"));
      session->with_document([&](editor::ScenarioDocument* d) { goal_ids = d->ids().goals; });
    });
  };
  const RunOutput out = run_navigation(r, load_app_config(default_config_path()));
  const RunResult& res = out.result;
  for (const std::string& e : res.events) std::printf("        %s\n", e.c_str());
  ASSERT_TRUE(box && start && goal && move_box && load);
  for (const auto* refused : {&box, &start, &load, &move_box}) {
    EXPECT_EQ((*refused)->http_status, 409) << (*refused)->answer.dump();
    EXPECT_NE((*refused)->answer.value("error", "").find("only goals may be edited"), std::string::npos)
        << (*refused)->answer.dump();
  }
  ASSERT_EQ(goal->http_status, 200) << goal->answer.dump();
  ASSERT_EQ(goal_ids.size(), 2u);
  // both goals reached (the new one after the first), and nothing else changed
  EXPECT_EQ(res.outcome, RunOutcome::kAllGoalsReached) << res.reason;
  ASSERT_EQ(res.goals.size(), 2u);
  EXPECT_TRUE(res.goals[0].reached && res.goals[1].reached);
  ASSERT_EQ(res.edits.size(), 1u);
  EXPECT_EQ(res.edits[0].op, "add");
  double nearest = 1e9;
  for (const PoseSample& s : res.trajectory) nearest = std::min(nearest, (s.p_W.head<2>() - Eigen::Vector2d(4.0, 1.5)).norm());
  EXPECT_LT(nearest, 0.5) << "the robot never came to the goal set from the page";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ptnav::app
