// Tests app/nav/live_world.hpp: edits queued from another thread reach the run only at a tick
// boundary (LiveWorld::apply), the bodies and the maps get the edited obstacles by id, a moved
// goal is planned for at once, and the run's result lists each edit with its time and the time of
// the first new plan after it. The step runs tick by tick without a clock (as nav_step_test.cpp).
#include "app/nav/live_world.hpp"

#include <cmath>
#include <algorithm>
#include <optional>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "app/nav/nav_step.hpp"
#include "tests/app/nav/nav_stand_ins.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

// The bodies' side: records every call.
struct RecordingWorld final : EditableWorld {
  std::vector<std::vector<std::string>> calls;
  std::vector<Obstacle> obstacles;
  int set_obstacles(const std::vector<Obstacle>& o, const std::vector<std::string>& ids) override {
    calls.push_back(ids);
    const int changed = static_cast<int>(o.size() > obstacles.size() ? o.size() - obstacles.size() : obstacles.size() - o.size());
    obstacles = o;
    return changed;
  }
};

// The line planner of the stand-ins, also counting set_world().
struct WorldPlanner final : HighLevelPlanner {
  testing_parts::LinePlanner line;
  std::vector<Scenario> worlds;
  HighLevelResult cycle(const HighLevelJob& job, bool v) override { return line.cycle(job, v); }
  double true_clearance(const Eigen::Vector2d& p) const override { return line.true_clearance(p); }
  NavTarget local_target(const Trajectory& tr, double t, const Eigen::Vector3d& pose, const NavTarget& cur,
                         bool new_plan) const override {
    return line.local_target(tr, t, pose, cur, new_plan);
  }
  std::string name() const override { return "line+world"; }
  void set_world(const Scenario& s, const ClearanceModel&) override { worlds.push_back(s); }
};

Scenario open_field() {
  Scenario s;
  s.name = "open";
  s.robot.start = {0, 0, 0};
  s.goals = {Goal{{4, 0}, std::nullopt}, Goal{{4, 4}, std::nullopt}};
  s.obstacles = {BoxObstacle{{2, 3, 0.5}, {1, 1, 1}, 0.0}};
  return s;
}

// The runner's part: ideal robot, planning jobs run at once and handed in at t + L.
struct LiveRun {
  Scenario scenario = open_field();
  NavigatorParams params;
  WorldPlanner planner;
  testing_parts::PController controller;
  NavStep step{scenario, params, &planner, &controller, nullptr};
  RecordingWorld world;
  LiveWorld live{scenario, {"goal-1", "goal-2"}, {"box-3"}, LiveWorld::Parts{&world, &planner, {}}};
  BackendState state;
  std::optional<HighLevelJob> pending;
  std::vector<HighLevelJob> jobs;
  std::int64_t k{0};

  LiveRun() {
    state.p_WB = {0, 0, 0.3};
    RunOptions o;
    o.fast = true;
    step.begin(state, "hand-made", o);
  }
  void tick() {
    live.apply(state.time, &step);  // the tick hook
    std::optional<HighLevelResult> finished;
    if (pending && state.time + 1e-9 >= step.adopt_at()) {
      finished = planner.cycle(*pending, false);
      pending.reset();
    }
    TickOutput out = step.tick(k++, state, std::move(finished));
    if (out.job) {
      pending = *out.job;
      jobs.push_back(*out.job);
    }
    const double dt = 1.0 / params.control_rate_hz;
    state.time += dt;
    state.p_WB += Eigen::Vector3d(out.command.v_x, out.command.v_y, 0) * dt;
    step.after_advance(state);
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) tick();
  }
  WorldEdit edit(std::string op, std::string id, std::int64_t revision) const {
    return WorldEdit{live.current(), {"goal-1", "goal-2"}, {"box-3"}, std::move(op), std::move(id), revision};
  }
};

TEST(LiveWorld, NamesTheBackendsObstaclesAtTheStart) {
  LiveRun r;
  ASSERT_EQ(r.world.calls.size(), 1u);
  EXPECT_EQ(r.world.calls[0], std::vector<std::string>{"box-3"});
  EXPECT_TRUE(r.planner.worlds.empty());  // nothing changed yet
}

TEST(LiveWorld, AnEditQueuedFromAnotherThreadWaitsForTheTickBoundary) {
  LiveRun r;
  r.ticks(100);
  WorldEdit e = r.edit("add", "box-9", 1);
  e.scenario.obstacles.push_back(BoxObstacle{{2, 0, 0.5}, {0.4, 0.4, 1}, 0.0});
  e.obstacle_ids.push_back("box-9");
  std::thread editor([&] { r.live.push(e); });
  editor.join();
  // queued, not applied: neither the world nor the run knows of it
  EXPECT_EQ(r.live.pending(), 1u);
  EXPECT_EQ(r.world.calls.size(), 1u);
  EXPECT_TRUE(r.step.result().edits.empty());
  const double t_edit = r.state.time;
  const std::size_t jobs_before = r.jobs.size();
  r.tick();
  // applied at that tick: bodies by id, the planner's maps, and a planning job at once
  EXPECT_EQ(r.live.pending(), 0u);
  ASSERT_EQ(r.world.calls.size(), 2u);
  EXPECT_EQ(r.world.calls[1], (std::vector<std::string>{"box-3", "box-9"}));
  ASSERT_EQ(r.planner.worlds.size(), 1u);
  EXPECT_EQ(r.planner.worlds[0].obstacles.size(), 2u);
  ASSERT_EQ(r.step.result().edits.size(), 1u);
  const EditEvent& ev = r.step.result().edits[0];
  EXPECT_DOUBLE_EQ(ev.t, t_edit);
  EXPECT_EQ(ev.op, "add");
  EXPECT_EQ(ev.id, "box-9");
  EXPECT_EQ(ev.revision, 1);
  EXPECT_NE(ev.effect.find("maps"), std::string::npos) << ev.effect;
  ASSERT_EQ(r.jobs.size(), jobs_before + 1);
  EXPECT_DOUBLE_EQ(r.jobs.back().t, t_edit);
  EXPECT_FALSE(ev.replan_t);  // the line planner keeps its plan: no new plan followed
}

TEST(LiveWorld, AMovedGoalIsPlannedForAtOnceAndTheReplanIsRecorded) {
  LiveRun r;
  r.ticks(200);
  ASSERT_EQ(r.step.goal_index(), 0);
  WorldEdit e = r.edit("move", "goal-1", 2);
  e.scenario.goals[0].position = {3, -2};
  r.live.push(e);
  const double t_edit = r.state.time;
  r.ticks(200);
  ASSERT_EQ(r.step.result().edits.size(), 1u);
  const EditEvent& ev = r.step.result().edits[0];
  EXPECT_EQ(ev.effect, "goals");
  // the job right after the edit is for the moved goal, as a new goal
  const auto job = std::find_if(r.jobs.begin(), r.jobs.end(), [&](const HighLevelJob& j) { return j.t >= t_edit - 1e-9; });
  ASSERT_NE(job, r.jobs.end());
  EXPECT_DOUBLE_EQ(job->t, t_edit);
  EXPECT_TRUE(job->goal_changed);
  EXPECT_EQ(job->goal_W, Eigen::Vector2d(3, -2));
  ASSERT_TRUE(ev.replan_t);
  EXPECT_NEAR(*ev.replan_t, t_edit + r.params.planner_latency_s, 1.5 / r.params.control_rate_hz);
  EXPECT_EQ(r.step.result().goals[0].position, Eigen::Vector2d(3, -2));
}

TEST(LiveWorld, RemovingTheCurrentGoalDrivesOnToTheNextAndAnEmptyListIsKept) {
  LiveRun r;
  r.ticks(50);
  WorldEdit e = r.edit("remove", "goal-1", 3);
  e.scenario.goals.erase(e.scenario.goals.begin());
  e.goal_ids = {"goal-2"};
  r.live.push(e);
  r.tick();
  EXPECT_EQ(r.step.goal_index(), 0);
  EXPECT_EQ(r.step.scenario().goals.size(), 1u);
  EXPECT_EQ(r.step.scenario().goals[0].position, Eigen::Vector2d(4, 4));
  WorldEdit none = e;
  none.scenario.goals.clear();
  none.goal_ids.clear();
  none.revision = 4;
  r.live.push(none);
  r.tick();
  EXPECT_EQ(r.step.scenario().goals.size(), 1u);
  EXPECT_EQ(r.step.result().edits.back().effect, "goals kept (a run needs a goal)");
}

TEST(LiveWorld, TerrainEditsAreRecordedAsNotAppliedDuringTheRun) {
  LiveRun r;
  r.tick();
  WorldEdit e = r.edit("add", "ramp-7", 5);
  e.scenario.terrain.push_back(Ramp{});
  r.live.push(e);
  r.tick();
  EXPECT_EQ(r.step.result().edits.back().effect, "terrain not applied during a run");
  EXPECT_EQ(r.world.calls.size(), 1u);
  EXPECT_TRUE(r.planner.worlds.empty());
}

}  // namespace
}  // namespace ptnav::app
