// Tests app/nav/navigator.hpp: the loop's own duties with simple stand-ins for the planner and the
// law on the ideal-robot backend (the real parts are exercised in nav_session_test.cpp):
// goal sequencing, the NaN guard, the deterministic --fast handoff, the planner-fault path.
#include "app/nav/navigator.hpp"

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include <gtest/gtest.h>

#include "app/backends/kinematic/kinematic_backend.hpp"
#include "tests/test_support.hpp"

namespace ptnav::app {
namespace {

// A straight line to the goal at 0.5 m/s; the local target is the trajectory point 2 s ahead
// (stands in for the real planner; optionally slow and failing).
class LinePlanner final : public HighLevelPlanner {
 public:
  double fail_after_t{1e9};
  int max_sleep_ms{0};
  std::mt19937 rng{1};
  HighLevelResult cycle(const HighLevelJob& job, bool) override {
    if (max_sleep_ms > 0)  // wall-time jitter that must not change a --fast run
      std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, max_sleep_ms)(rng)));
    HighLevelResult r;
    if (job.t >= fail_after_t) {
      r.event = PlanEvent::kFailed;
      r.reason = "injected failure";
      return r;
    }
    if (!job.goal_changed && !job.current.empty()) return r;  // keep
    const Eigen::Vector2d d = job.goal_W - job.p_W;
    const double T = std::max(0.1, d.norm() / 0.5);
    r.event = PlanEvent::kNewPlan;
    r.trajectory.pieces.push_back(constant_acceleration_piece(job.p_W, d / T, Eigen::Vector2d::Zero(), T));
    r.trajectory.start_time = job.plan_start_t;
    r.reason = "new goal";
    return r;
  }
  double true_clearance(const Eigen::Vector2d&) const override { return 10.0; }
  NavTarget local_target(const Trajectory& tr, double t, const Eigen::Vector3d& pose, const NavTarget& cur,
                           bool new_plan) const override {
    const bool reached = cur.valid && ((cur.target_W - pose.head<2>()).norm() < 0.1 || t >= cur.t0 + cur.T);
    if (cur.valid && !new_plan && !reached) return cur;
    const double tau = std::min(tr.duration(), std::max(0.0, t - tr.start_time) + 2.0);
    NavTarget lt;
    lt.valid = true;
    lt.target_W = tr.position(tau);
    lt.T = 2.0;
    lt.t0 = t;
    return lt;
  }
  std::string name() const override { return "line"; }
};

// Proportional drive to the target in the body frame (stands in for the PT law); NaN on demand.
class PController final : public LocalController {
 public:
  double nan_at{1e9};
  NavTarget target;
  void set_target(const NavTarget& t) override { target = t; }
  VelocityCommand step(const Eigen::Vector3d& pose, double t, ControlDiag* diag) override {
    if (t >= nan_at) return VelocityCommand{std::nan(""), 0.0, 0.0};
    const Eigen::Vector2d d = target.target_W - pose.head<2>();
    const double c = std::cos(pose.z()), s = std::sin(pose.z());
    diag->r = d.norm();
    const double k = 1.0 / std::max(0.1, target.T - (t - target.t0));
    return VelocityCommand{k * (c * d.x() + s * d.y()), k * (-s * d.x() + c * d.y()), 0.0};
  }
  Eigen::Vector2d field(const Eigen::Vector3d& pose, double) const override { return target.target_W - pose.head<2>(); }
  std::string name() const override { return "p"; }
};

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
  ASSERT_GT(r.loop_period_s.count, 100);
  EXPECT_NEAR(r.loop_period_s.mean(), 0.002, 0.0005);  // the mean period (not a timing bound on this machine)
  EXPECT_NEAR(r.wall_time, r.sim_time, 0.5 + 0.2 * r.sim_time);
}

}  // namespace
}  // namespace ptnav::app
