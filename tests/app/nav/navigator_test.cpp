// Tests app/nav/navigator.hpp: the loop's own duties with simple stand-ins for the planner and the
// law on the ideal-robot backend (the real parts are exercised in nav_session_test.cpp):
// goal sequencing, the NaN guard, the deterministic --fast handoff, the planner-fault path.
#include "app/nav/navigator.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "app/backends/kinematic/kinematic_backend.hpp"
#include "tests/app/nav/nav_stand_ins.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

using testing_parts::LinePlanner;
using testing_parts::PController;

// The ideal robot, asserting that every command it receives is finite.
class CheckingBackend final : public RobotBackend {
 public:
  explicit CheckingBackend(const Scenario& s) : inner(s, KinematicBackendParams{}, make_clearance_model(s)) {}
  KinematicBackend inner;
  int non_finite{0};
  BackendCapabilities capabilities() const override { return inner.capabilities(); }
  const BackendState& state() const override { return inner.state(); }
  void send(const VelocityCommand& c) override {
    if (!std::isfinite(c.v_x) || !std::isfinite(c.v_y) || !std::isfinite(c.omega)) ++non_finite;
    inner.send(c);
  }
  void advance(double dt) override { inner.advance(dt); }
};

Scenario open_field() {
  Scenario s;
  s.name = "open";
  s.robot.start = {0, 0, 0};
  s.goals = {Goal{{3, 0}, std::nullopt}, Goal{{3, 3}, std::nullopt}};
  return s;
}

TEST(Navigator, VisitsTheGoalsInOrder) {
  const Scenario s = open_field();
  CheckingBackend b(s);
  Navigator nav(s, NavigatorParams{}, &b, std::make_unique<LinePlanner>(), std::make_unique<PController>(), nullptr);
  RunOptions o;
  o.fast = true;
  o.timeout_s = 60;
  const RunResult r = nav.run(o);
  EXPECT_EQ(r.outcome, RunOutcome::kAllGoalsReached) << r.reason;
  ASSERT_EQ(r.goals.size(), 2u);
  EXPECT_TRUE(r.goals[0].reached);
  EXPECT_TRUE(r.goals[1].reached);
  EXPECT_LT(r.goals[0].time, r.goals[1].time);
  EXPECT_EQ(r.replans, 2);  // one plan per goal
  EXPECT_NEAR(r.path_length, 6.0, 0.5);
  EXPECT_EQ(b.non_finite, 0);
}

TEST(Navigator, NonFiniteCommandNeverReachesTheBackend) {
  testing::AllowLogWarnings allow;
  const Scenario s = open_field();
  CheckingBackend b(s);
  auto c = std::make_unique<PController>();
  c->nan_at = 1.0;
  Navigator nav(s, NavigatorParams{}, &b, std::make_unique<LinePlanner>(), std::move(c), nullptr);
  RunOptions o;
  o.fast = true;
  const RunResult r = nav.run(o);
  EXPECT_EQ(r.outcome, RunOutcome::kControllerFault);
  EXPECT_EQ(r.nan_commands, 1);
  EXPECT_EQ(b.non_finite, 0);
  EXPECT_TRUE(r.stop_commanded);
  EXPECT_LT(r.final_speed, 0.05);
  EXPECT_NE(r.reason.find("non-finite"), std::string::npos);
}

TEST(Navigator, FastModeIsDeterministicWhateverThePlannerTakes) {
  const Scenario s = open_field();
  std::vector<PoseSample> first;
  for (int run = 0; run < 2; ++run) {
    CheckingBackend b(s);
    auto p = std::make_unique<LinePlanner>();
    p->max_sleep_ms = 3;
    p->rng.seed(static_cast<unsigned>(run + 7));  // different wall-time jitter each run
    Navigator nav(s, NavigatorParams{}, &b, std::move(p), std::make_unique<PController>(), nullptr);
    RunOptions o;
    o.fast = true;
    const RunResult r = nav.run(o);
    ASSERT_EQ(r.outcome, RunOutcome::kAllGoalsReached);
    if (run == 0) first = r.trajectory;
    else EXPECT_EQ(first, r.trajectory);
  }
}

TEST(Navigator, RepeatedPlannerFailureStopsTheRobot) {
  testing::AllowLogWarnings allow;
  const Scenario s = open_field();
  CheckingBackend b(s);
  auto p = std::make_unique<LinePlanner>();
  p->fail_after_t = 1.0;
  NavigatorParams np;
  np.max_plan_failures = 3;
  Navigator nav(s, np, &b, std::move(p), std::make_unique<PController>(), nullptr);
  RunOptions o;
  o.fast = true;
  const RunResult r = nav.run(o);
  EXPECT_EQ(r.outcome, RunOutcome::kPlannerFault);
  EXPECT_EQ(r.plan_failures, 3);
  EXPECT_TRUE(r.stop_commanded);
  EXPECT_LT(r.final_speed, 0.05);
  EXPECT_NE(r.reason.find("3 time(s) in a row"), std::string::npos) << r.reason;
}

TEST(Navigator, TimeoutEndsTheRun) {
  testing::AllowLogWarnings allow;
  Scenario s = open_field();
  s.goals = {Goal{{30, 0}, std::nullopt}};
  CheckingBackend b(s);
  Navigator nav(s, NavigatorParams{}, &b, std::make_unique<LinePlanner>(), std::make_unique<PController>(), nullptr);
  RunOptions o;
  o.fast = true;
  o.timeout_s = 5.0;
  const RunResult r = nav.run(o);
  EXPECT_EQ(r.outcome, RunOutcome::kTimeout);
  EXPECT_NEAR(r.sim_time, 5.0, 0.01);
}

// A real-time run completes with the same outcome as a fast one, and is paced by the clock: every
// tick after the first was timed, and the run never got ahead of sim time (each tick waits for its
// deadline). How regular the period is on this machine is measured, not asserted:
// BM_NavigatorRealTimeLoopPeriod in tests/bench/nav_loop_bench.cpp.
TEST(Navigator, RealTimeModeRunsAtTheControlRate) {
  Scenario s = open_field();
  s.goals = {Goal{{0.5, 0}, std::nullopt}};
  CheckingBackend b(s);
  Navigator nav(s, NavigatorParams{}, &b, std::make_unique<LinePlanner>(), std::make_unique<PController>(), nullptr);
  RunOptions o;
  o.fast = false;
  o.timeout_s = 3.0;
  const RunResult r = nav.run(o);
  EXPECT_EQ(r.outcome, RunOutcome::kAllGoalsReached);
  EXPECT_TRUE(r.goals[0].reached);
  ASSERT_GT(r.loop_period_s.count, 100);
  EXPECT_EQ(r.loop_period_s.count, r.ticks);  // one measured period per tick after the first
  EXPECT_NEAR(r.sim_time, static_cast<double>(r.ticks) / NavigatorParams{}.control_rate_hz, 1e-6);
  EXPECT_GE(r.wall_time, r.sim_time);  // paced: never ahead of the clock (a lower bound only)
  EXPECT_EQ(b.non_finite, 0);
}

}  // namespace
}  // namespace ptnav::app
