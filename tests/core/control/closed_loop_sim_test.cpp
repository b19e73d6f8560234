// Tests core/control/closed_loop_sim.hpp: the controller on the nonlinear model (3) at 500 Hz:
// convergence by T over >= 1000 seeded cases with the limits off, graceful degradation with the
// A1 limits on, the bound of Proposition 2 on the realised inputs, disturbances as pose jumps, and
// the naive zero-order hold as the negative control.
#include "core/control/closed_loop_sim.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/control/reactive_laws.hpp"

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;

// A random case of issue 2: r0 in [0.1, 10] m, delta0 in [-pi, pi), T in [0.5, 10] s (on the
// 2 ms grid), m in {1, 2, 3}; the target at the origin.
struct Case {
  ClosedLoopSetup setup;
  int m{1};
  double r0{0};
  double delta0{0};
};
Case random_case(std::mt19937_64* rng, int i) {
  std::uniform_real_distribution<double> r0(0.1, 10), d0(-kPi, kPi), Td(0.5, 10), b(-kPi, kPi);
  Case c;
  c.r0 = r0(*rng);
  c.delta0 = d0(*rng);
  const double bearing = b(*rng);  // direction target -> robot
  c.setup.start = {c.r0 * std::cos(bearing), c.r0 * std::sin(bearing), wrap_angle(bearing + kPi - c.delta0)};
  c.setup.T = std::round(Td(*rng) * 500.0) / 500.0;
  c.m = 1 + i % 3;
  return c;
}

TEST(ClosedLoopSim, DisturbanceIsAPoseJumpAtItsTick) {
  ReactiveParams p;
  p.limits.enabled = false;
  ClosedLoopSetup s;
  s.start = {2, 0, kPi};
  s.duration_s = 1.0;
  s.disturbances = {{0.5, 0.1, -0.2, 0.3}};
  const ClosedLoopResult r = simulate_closed_loop(p, s);
  ASSERT_EQ(r.samples.size(), 501u);
  const ClosedLoopSample& before = r.samples[249];
  const ClosedLoopSample& at = r.samples[250];
  EXPECT_DOUBLE_EQ(at.t, 0.5);
  const Pose2 expected = integrate_twist(before.pose, before.out.twist, r.h);
  EXPECT_NEAR(at.pose.x, expected.x + 0.1, 1e-12);
  EXPECT_NEAR(at.pose.y, expected.y - 0.2, 1e-12);
  EXPECT_NEAR(at.pose.yaw, wrap_angle(expected.yaw + 0.3), 1e-12);
  ClosedLoopSetup bad = s;
  bad.duration_s = -1;
  EXPECT_THROW((void)simulate_closed_loop(p, bad), std::invalid_argument);
}

// Limits off (the cases demand up to tens of m/s): on (3) at 500 Hz the robot is at the target at
// T, r(T) < 1e-3 m and |delta(T)| < 1e-3 rad, with r_stop = 1e-5 m; and the realised |v_r| stays
// within the bound of Proposition 2, (k_r + (1+m)/T) r0, up to 1 % (the state of (3) drifts from
// (4) within a step).
TEST(ClosedLoopSim, PropertyConvergesByTOnTheNonlinearModelWithLimitsOff) {
  std::mt19937_64 rng(1);
  ReactiveParams p;
  p.limits.enabled = false;
  p.r_stop = 1e-5;
  double worst_r = 0, worst_d = 0, worst_bound = 0;
  for (int i = 0; i < 1000; ++i) {
    Case c = random_case(&rng, i);
    p.pt.m = c.m;
    c.setup.duration_s = c.setup.T;
    const ClosedLoopResult run = simulate_closed_loop(p, c.setup);
    const ReactiveOutput& at_T = run.samples.back().out;
    ASSERT_LT(at_T.polar.r, 1e-3) << i;
    ASSERT_LT(std::abs(at_T.polar.delta), 1e-3) << i;
    worst_r = std::max(worst_r, at_T.polar.r);
    worst_d = std::max(worst_d, std::abs(at_T.polar.delta));
    const double bound_r = pt_rate_constant(p.pt.k_r, c.m, c.setup.T) * c.r0;
    for (const ClosedLoopSample& s : run.samples) {
      ASSERT_TRUE(std::isfinite(s.out.twist.v_x) && std::isfinite(s.out.twist.v_y) && std::isfinite(s.out.twist.omega));
      ASSERT_LE(std::abs(s.out.rates.v_r), 1.01 * bound_r) << i << " t=" << s.t;
      worst_bound = std::max(worst_bound, std::abs(s.out.rates.v_r) / bound_r);
    }
  }
  RecordProperty("worst_r_at_T", std::to_string(worst_r));
  RecordProperty("worst_delta_at_T", std::to_string(worst_d));
  RecordProperty("worst_vr_over_bound", std::to_string(worst_bound));
}

// Limits on (A1: 1.0 m/s, 0.4 m/s, 1.0 rad/s), r_stop 3 cm: many random cases cannot make T.
// What we promise instead: every command is finite and within the limits; a run that was never
// saturated arrives by T as above; a run that misses T has reported saturation before T and
// reports a positive arrival slip at T; and every run still reaches r_stop afterwards (the
// extension (9)), within T + 30 s.
TEST(ClosedLoopSim, PropertyDegradesGracefullyWithLimitsOn) {
  std::mt19937_64 rng(2);
  ReactiveParams p;  // limits on
  int missed = 0, never_saturated = 0;
  for (int i = 0; i < 1000; ++i) {
    Case c = random_case(&rng, i);
    p.pt.m = c.m;
    c.setup.duration_s = c.setup.T + 30.0;
    c.setup.end_on_arrival = true;
    const ClosedLoopResult run = simulate_closed_loop(p, c.setup);
    const auto k_T = static_cast<std::size_t>(std::llround(c.setup.T / run.h));
    bool saturated_before_T = false;
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const ReactiveOutput& o = run.samples[k].out;
      ASSERT_LE(std::abs(o.twist.v_x), p.limits.vx_max * (1 + 1e-12)) << i;
      ASSERT_LE(std::abs(o.twist.v_y), p.limits.vy_max * (1 + 1e-12)) << i;
      ASSERT_LE(std::abs(o.twist.omega), p.limits.wz_max * (1 + 1e-12)) << i;
      ASSERT_NE(o.phase, ReactivePhase::kFault) << i;
      if (k < k_T && o.saturated) saturated_before_T = true;
    }
    // The run ends at arrival; it arrived by T if that was at or before the tick of T.
    ASSERT_EQ(run.samples.back().out.phase, ReactivePhase::kStopped) << i << " r_end = " << run.samples.back().out.polar.r;
    const bool arrived = run.samples.size() - 1 <= k_T;
    if (!saturated_before_T) {
      ++never_saturated;
      ASSERT_TRUE(arrived) << i;
    }
    if (!arrived) {
      ++missed;
      ASSERT_TRUE(saturated_before_T) << i;
      ASSERT_GT(run.samples[k_T].out.arrival_slip_s, 0.0) << i;
    }
  }
  // The random set exercises both branches.
  EXPECT_GT(missed, 100);
  EXPECT_GT(never_saturated, 10);
  RecordProperty("missed_T", missed);
}

// With T from choose_prescribed_time the limits hold along the nominal solution of (4); on (3)
// the state drifts a little from it, so a run may saturate, but by at most 5 % (scale > 0.95), and
// >= 95 % of the runs reach r_stop by T.
TEST(ClosedLoopSim, FeasibleTFromTheHelperArrivesOnTime) {
  std::mt19937_64 rng(3);
  ReactiveParams p;
  int on_time = 0;
  const int n = 150;
  for (int i = 0; i < n; ++i) {
    Case c = random_case(&rng, i);
    p.pt.m = c.m;
    const PrescribedTimeChoice choice = choose_prescribed_time(p, polar_state(c.setup.start, {0, 0}), 0.5);
    ASSERT_EQ(choice.status, PrescribedTimeStatus::kOk);
    c.setup.T = std::ceil(choice.T * 500.0) / 500.0;
    c.setup.duration_s = c.setup.T;
    c.setup.end_on_arrival = true;
    const ClosedLoopResult run = simulate_closed_loop(p, c.setup);
    double worst_scale = 1.0;
    for (const ClosedLoopSample& s : run.samples) worst_scale = std::min(worst_scale, s.out.scale);
    EXPECT_GT(worst_scale, 0.95) << i;
    if (run.samples.back().out.phase == ReactivePhase::kStopped) ++on_time;
  }
  EXPECT_GE(on_time, n * 95 / 100) << on_time;
  RecordProperty("on_time", on_time);
}

// Negative control on (3): the naive zero-order hold of (7), allocated by (6) and held over each
// step, misses the target at T by centimetres at 100 Hz, where the integrated gain does not.
TEST(ClosedLoopSim, NaiveZeroOrderHoldMissesOnTheNonlinearModel) {
  ReactiveParams p;
  p.limits.enabled = false;
  p.control_rate_hz = 100.0;
  p.r_stop = 1e-5;
  const double h = 0.01, T = 4.0;
  Pose2 pose{std::sqrt(2.0), -std::sqrt(2.0), 0.0};
  double naive_worst_after = 0.0;
  for (int k = 0; k < 400; ++k) {
    const PolarState s = polar_state(pose, {0, 0});
    const BodyTwist u = allocate_twist(p.alpha, s, pt_law(p.pt, T, s, k * h));
    pose = integrate_twist(pose, u, h);
    if (k * h > 3.5) naive_worst_after = std::max(naive_worst_after, polar_state(pose, {0, 0}).r);
  }
  EXPECT_GT(naive_worst_after, 1e-2);
  ClosedLoopSetup s;
  s.start = {std::sqrt(2.0), -std::sqrt(2.0), 0.0};
  s.duration_s = T;
  const ClosedLoopResult run = simulate_closed_loop(p, s);
  EXPECT_LT(run.samples.back().out.polar.r, 1e-3);
}

}  // namespace
}  // namespace ptnav
