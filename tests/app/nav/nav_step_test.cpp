// Tests app/nav/nav_step.hpp: the navigation step alone, tick by tick, without a thread, a clock
// or a sleep. The test plays the runner: it hands in hand-made BackendState values (an ideal robot
// integrated here from the commands the step asks to send), runs the posted planning job on a
// stand-in planner itself and hands the result in at the job's t + L, as the fast mode does.
#include "app/nav/nav_step.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "tests/app/nav/nav_stand_ins.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

using testing_parts::LinePlanner;
using testing_parts::PController;

bool finite(const VelocityCommand& c) { return std::isfinite(c.v_x) && std::isfinite(c.v_y) && std::isfinite(c.omega); }
double speed(const VelocityCommand& c) { return std::hypot(c.v_x, c.v_y) + std::abs(c.omega); }

Scenario field_with(std::vector<Goal> goals) {
  Scenario s;
  s.name = "open";
  s.robot.start = {0, 0, 0};
  s.goals = std::move(goals);
  return s;
}

BackendState state_at(double t, const Eigen::Vector2d& p, double yaw = 0.0) {
  BackendState st;
  st.time = t;
  st.p_WB = Eigen::Vector3d(p.x(), p.y(), 0.3);
  st.R_WB = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return st;
}

// The runner's part, without a clock: one tick at the current state, the job run on the planner
// and handed in at its t + L, the command applied to an ideal robot for dt.
struct Harness {
  Scenario scenario;
  NavigatorParams params;
  LinePlanner planner;
  PController controller;
  NavStep step;
  BackendState state;
  std::optional<HighLevelJob> pending;
  std::vector<HighLevelJob> jobs;          // every job the step posted
  std::vector<VelocityCommand> sent;       // every command the step asked to send
  std::int64_t k{0};
  double dt;

  explicit Harness(Scenario s, NavigatorParams p = {})
      : scenario(std::move(s)), params(p), step(scenario, params, &planner, &controller, nullptr),
        state(state_at(0.0, Eigen::Vector2d(scenario.robot.start.x(), scenario.robot.start.y()))),
        dt(1.0 / params.control_rate_hz) {
    RunOptions o;
    o.fast = true;
    o.timeout_s = 120.0;
    step.begin(state, "hand-made", o);
  }

  // One tick; `override_result` replaces the planner's answer to the job being handed in.
  TickOutput tick(std::optional<HighLevelResult> override_result = std::nullopt) {
    std::optional<HighLevelResult> finished;
    if (pending && state.time + 1e-9 >= step.adopt_at()) {
      finished = override_result ? *override_result : planner.cycle(*pending, false);
      pending.reset();
    }
    TickOutput out = step.tick(k++, state, std::move(finished));
    if (out.job) {
      pending = *out.job;
      jobs.push_back(*out.job);
    }
    if (out.send) sent.push_back(out.command);
    if (!out.done) advance(out.send ? out.command : VelocityCommand{});
    return out;
  }

  void advance(const VelocityCommand& c) {
    const double yaw = state.yaw();
    const Eigen::Vector2d v_W(std::cos(yaw) * c.v_x - std::sin(yaw) * c.v_y,
                              std::sin(yaw) * c.v_x + std::cos(yaw) * c.v_y);
    const Eigen::Vector2d p = state.position2() + v_W * dt;
    const double t = state.time + dt;
    state = state_at(t, p, yaw + c.omega * dt);
    state.v_WB_W = Eigen::Vector3d(v_W.x(), v_W.y(), 0.0);
    step.after_advance(state);
  }

  // Ticks until the run ends or `max_ticks` passed; the last output.
  TickOutput run(int max_ticks) {
    TickOutput out;
    for (int i = 0; i < max_ticks; ++i) {
      out = tick();
      if (out.done) break;
    }
    return out;
  }

  // Ticks until the first plan was adopted and the command is non-zero (at most 1 s of sim time).
  TickOutput until_moving() {
    TickOutput out;
    for (int i = 0; i < static_cast<int>(params.control_rate_hz); ++i) {
      out = tick();
      if (out.done || speed(out.command) > 1e-6) break;
    }
    return out;
  }
};

bool has_event(const RunResult& r, const std::string& text) {
  for (const std::string& e : r.events)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

TEST(NavStep, RequestsAPlanningJobAtTheStart) {
  Harness h(field_with({Goal{{3, 1}, std::nullopt}}));
  const TickOutput first = h.tick();
  ASSERT_TRUE(first.job.has_value()) << "no planning job at the first tick";
  EXPECT_FALSE(first.done);
  EXPECT_EQ(first.job->goal_index, 0);
  EXPECT_EQ(first.job->goal_W, Eigen::Vector2d(3, 1));
  EXPECT_TRUE(first.job->goal_changed);
  EXPECT_EQ(first.job->p_W, Eigen::Vector2d(0, 0));
  EXPECT_NEAR(first.job->plan_start_t, h.params.planner_latency_s, 1e-12);  // t + L
  EXPECT_TRUE(first.job->current.empty());
  EXPECT_EQ(speed(first.command), 0.0);  // nothing to follow yet: the robot stands
  EXPECT_TRUE(h.step.job_in_flight());
  // One job in flight at a time: none while the first is not handed in, and no motion.
  const TickOutput second = h.tick();
  EXPECT_FALSE(second.job.has_value());
  EXPECT_EQ(speed(second.command), 0.0);
}

TEST(NavStep, AdoptsAFinishedPlanAndDrivesTowardsTheTarget) {
  Harness h(field_with({Goal{{3, 1}, std::nullopt}}));
  const TickOutput out = h.until_moving();
  ASSERT_FALSE(out.done) << h.step.result().reason;
  EXPECT_EQ(h.step.result().replans, 1);
  EXPECT_EQ(h.step.result().planning_cycles, 1);
  ASSERT_TRUE(h.step.target().valid);
  // Adopted at the job's t + L (not before: the planner's latency is respected).
  EXPECT_GE(h.state.time + 1e-9, h.params.planner_latency_s);
  EXPECT_LT(h.state.time, h.params.planner_latency_s + 2.0 / h.params.control_rate_hz);
  // The command points at the local target, which lies on the way to the goal.
  const Eigen::Vector2d cmd_W(out.command.v_x, out.command.v_y);  // yaw 0: body = world
  ASSERT_GT(cmd_W.norm(), 1e-3);
  const Eigen::Vector2d to_goal = Eigen::Vector2d(3, 1) - h.state.position2();
  EXPECT_GT(cmd_W.normalized().dot(to_goal.normalized()), 0.99);
  const Eigen::Vector2d to_target = h.step.target().target_W - h.state.position2();
  EXPECT_GT(cmd_W.normalized().dot(to_target.normalized()), 0.99);
}

TEST(NavStep, ReachingTheGoalWithinToleranceEndsTheRun) {
  // Two goals driven in closed loop: the run ends at the second with every goal reached.
  Harness h(field_with({Goal{{2, 0}, std::nullopt}, Goal{{2, 2}, std::nullopt}}));
  const TickOutput out = h.run(60 * 500);
  ASSERT_TRUE(out.done);
  const RunResult& r = h.step.result();
  EXPECT_EQ(r.outcome, RunOutcome::kAllGoalsReached) << r.reason;
  ASSERT_EQ(r.goals.size(), 2u);
  EXPECT_TRUE(r.goals[0].reached);
  EXPECT_TRUE(r.goals[1].reached);
  EXPECT_LT(r.goals[0].time, r.goals[1].time);
  EXPECT_LE((h.state.position2() - Eigen::Vector2d(2, 2)).norm(), h.params.goal_tolerance);
  // A job for the second goal was posted with goal_changed, from near the first goal.
  bool second_goal_job = false;
  for (const HighLevelJob& j : h.jobs)
    if (j.goal_index == 1 && j.goal_changed) {
      second_goal_job = true;
      EXPECT_LE((j.p_W - Eigen::Vector2d(2, 0)).norm(), h.params.goal_tolerance + 1e-9);
    }
  EXPECT_TRUE(second_goal_job);
}

TEST(NavStep, GoalToleranceIsTheBoundary) {
  // Hand-placed states: just outside the tolerance the run goes on, just inside it ends.
  Harness h(field_with({Goal{{3, 0}, std::nullopt}}));
  const double tol = h.params.goal_tolerance;
  h.state = state_at(0.0, Eigen::Vector2d(3.0 - tol - 0.01, 0));
  EXPECT_FALSE(h.step.tick(0, h.state, std::nullopt).done);
  h.state = state_at(0.002, Eigen::Vector2d(3.0 - tol + 0.01, 0));
  const TickOutput in = h.step.tick(1, h.state, std::nullopt);
  EXPECT_TRUE(in.done);
  EXPECT_EQ(h.step.result().outcome, RunOutcome::kAllGoalsReached);
  EXPECT_TRUE(h.step.result().goals[0].reached);
}

// A robot fault (`fall` or a backend fault string) at a moving robot ends the run at once.
void expect_robot_fault(bool fall) {
  testing::AllowLogWarnings allow;
  Harness h(field_with({Goal{{3, 0}, std::nullopt}}));
  ASSERT_GT(speed(h.until_moving().command), 1e-3);
  for (int i = 0; i < 50; ++i) ASSERT_FALSE(h.tick().done);
  const std::size_t sent_before = h.sent.size();
  if (fall) h.state.fallen = true;
  else h.state.fault = "motor over-temperature";
  const TickOutput out = h.tick();
  EXPECT_TRUE(out.done);
  EXPECT_FALSE(out.send && speed(out.command) > 0.0) << "a moving command sent at a fault";
  EXPECT_FALSE(out.job.has_value());
  EXPECT_EQ(h.sent.size(), sent_before + (out.send ? 1u : 0u));
  const RunResult& r = h.step.result();
  EXPECT_EQ(r.outcome, RunOutcome::kRobotFault);
  EXPECT_TRUE(has_event(r, "robot commanded to stop")) << r.reason;
  if (fall) {
    EXPECT_EQ(r.falls, 1);
    EXPECT_NE(r.reason.find("fell"), std::string::npos) << r.reason;
  } else {
    EXPECT_NE(r.reason.find("motor over-temperature"), std::string::npos) << r.reason;
  }
}

// The stuck watchdog: a robot held in place (pressed against something) that keeps colliding for
// `seconds` of sim time, one contact event per second, while the step commands it on.
RunResult held_against_an_obstacle(NavigatorParams params, double seconds, double creep_m_s = 0.0) {
  testing::AllowLogWarnings allow;
  Harness h(field_with({Goal{{5, 0}, std::nullopt}}), params);
  EXPECT_GT(speed(h.until_moving().command), 1e-3);
  const Eigen::Vector2d held = h.state.position2();
  const double t0 = h.state.time;
  double next_contact = t0 + 0.5;
  std::int64_t contacts = 0;
  while (h.state.time < t0 + seconds) {
    if (h.tick().done) break;
    // The body does not get through: it stays where it was (or creeps along at creep_m_s).
    h.state.p_WB.head<2>() = held + Eigen::Vector2d(creep_m_s * (h.state.time - t0), 0.0);
    if (h.state.time >= next_contact) {
      ++contacts;
      next_contact += 1.0;
    }
    h.state.collision_events = contacts;  // the backend's running count
  }
  return h.step.result();
}

TEST(NavStep, ARobotPressedAgainstAnObstacleEndsAsStuck) {
  NavigatorParams p;
  p.stuck_time_s = 10.0;
  const RunResult r = held_against_an_obstacle(p, 30.0);
  EXPECT_EQ(r.outcome, RunOutcome::kRobotFault);
  EXPECT_NE(r.reason.find("stuck against an obstacle"), std::string::npos) << r.reason;
  EXPECT_TRUE(has_event(r, "robot commanded to stop")) << r.reason;
  // It fires once the window has passed, not at the first contacts, nor at the timeout.
  EXPECT_GE(r.sim_time, 10.0);
  EXPECT_LT(r.sim_time, 12.0);
  EXPECT_GE(r.collisions, p.stuck_collisions);
}

TEST(NavStep, ContactWhileMakingProgressOrTheWatchdogOffIsNotStuck) {
  NavigatorParams p;
  p.stuck_time_s = 10.0;
  // Brushing along an obstacle at 0.05 m/s: 0.3 m every 6 s, the window never closes.
  EXPECT_NE(held_against_an_obstacle(p, 30.0, 0.05).outcome, RunOutcome::kRobotFault);
  // Standing still but touching less often than stuck_collisions in the window.
  p.stuck_collisions = 40;
  EXPECT_NE(held_against_an_obstacle(p, 30.0).outcome, RunOutcome::kRobotFault);
  p.stuck_collisions = 3;
  p.stuck_time_s = 0.0;  // off
  EXPECT_NE(held_against_an_obstacle(p, 30.0).outcome, RunOutcome::kRobotFault);
}

TEST(NavStep, FallEndsTheRunAsARobotFault) { expect_robot_fault(true); }
TEST(NavStep, BackendFaultEndsTheRunAsARobotFault) { expect_robot_fault(false); }

TEST(NavStep, RepeatedPlannerFailuresStopTheRobotAndEndAsAPlannerFault) {
  testing::AllowLogWarnings allow;
  NavigatorParams np;
  np.max_plan_failures = 3;
  Harness h(field_with({Goal{{10, 0}, std::nullopt}}), np);
  h.planner.fail_after_t = 1.0;
  ASSERT_GT(speed(h.until_moving().command), 1e-3);
  bool stopped_after_failure = false;
  TickOutput out;
  for (int i = 0; i < 10 * 500 && !out.done; ++i) {
    out = h.tick();
    if (h.step.result().plan_failures >= 1 && !out.done) {
      // from the first failure on, the robot is commanded to stand
      EXPECT_EQ(speed(out.command), 0.0) << "t=" << h.state.time;
      stopped_after_failure = true;
    }
  }
  ASSERT_TRUE(out.done);
  EXPECT_TRUE(stopped_after_failure);
  const RunResult& r = h.step.result();
  EXPECT_EQ(r.outcome, RunOutcome::kPlannerFault);
  EXPECT_EQ(r.plan_failures, 3);
  EXPECT_FALSE(out.send && speed(out.command) > 0.0);
  EXPECT_NE(r.reason.find("3 time(s) in a row"), std::string::npos) << r.reason;
  EXPECT_TRUE(has_event(r, "robot commanded to stop"));
}

TEST(NavStep, AFatalPlannerFailureEndsTheRunAtOnce) {
  testing::AllowLogWarnings allow;
  Harness h(field_with({Goal{{10, 0}, std::nullopt}}));
  h.planner.fail_after_t = 0.0;
  h.planner.fatal = true;
  const TickOutput out = h.run(500);
  ASSERT_TRUE(out.done);
  EXPECT_EQ(h.step.result().outcome, RunOutcome::kPlannerFault);
  EXPECT_EQ(h.step.result().plan_failures, 1);
  EXPECT_EQ(h.planner.cycles, 1);
}

TEST(NavStep, ANonFiniteCommandIsNeverSent) {
  testing::AllowLogWarnings allow;
  Harness h(field_with({Goal{{3, 0}, std::nullopt}}));
  h.controller.nan_at = 1.0;
  const TickOutput out = h.run(5 * 500);
  ASSERT_TRUE(out.done);
  const RunResult& r = h.step.result();
  EXPECT_EQ(r.outcome, RunOutcome::kControllerFault);
  EXPECT_EQ(r.nan_commands, 1);
  EXPECT_NEAR(r.sim_time, 1.0, 1.5 / h.params.control_rate_hz);
  ASSERT_FALSE(h.sent.empty());
  for (const VelocityCommand& c : h.sent) EXPECT_TRUE(finite(c));
  EXPECT_EQ(speed(h.sent.back()), 0.0);  // the last command is a stop
  EXPECT_GT(speed(h.sent[h.sent.size() - 2]), 1e-3);  // the robot was moving before
  EXPECT_NE(r.reason.find("non-finite"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace ptnav::app
