// Tests core/control/reactive_controller.hpp: phases, stop inside r_stop, the delta hysteresis at
// ±pi, the common-factor saturation and its report, NaN safety, and the feasible-T helpers.
#include "core/control/reactive_controller.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/control/reactive_laws.hpp"

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;

ReactiveParams unlimited() {
  ReactiveParams p;
  p.limits.enabled = false;
  return p;
}

bool finite(const ReactiveOutput& o) {
  return std::isfinite(o.twist.v_x) && std::isfinite(o.twist.v_y) && std::isfinite(o.twist.omega) &&
         std::isfinite(o.rates.v_r) && std::isfinite(o.rates.v_delta) && std::isfinite(o.rates_law.v_r) &&
         std::isfinite(o.rates_law.v_delta) && std::isfinite(o.polar.r) && std::isfinite(o.polar.delta) &&
         std::isfinite(o.delta_used) && std::isfinite(o.tau) && std::isfinite(o.scale) &&
         std::isfinite(o.predicted_arrival_s) && std::isfinite(o.arrival_slip_s);
}

TEST(ReactiveController, IdleWithoutTarget) {
  ReactiveState st;
  const ReactiveOutput o = step_reactive(ReactiveParams{}, {1, 2, 3}, 0.0, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kIdle);
  EXPECT_EQ(o.twist, BodyTwist{});
  EXPECT_EQ(st.steps, 1);
}

TEST(ReactiveController, PhasesFollowTheClockAndTheControllerChoice) {
  ReactiveParams p = unlimited();
  ReactiveState st;
  set_reactive_target({0, 0}, 10.0, 4.0, &st);
  const Pose2 pose{2, 0, kPi};  // target straight ahead at 2 m
  ReactiveOutput o = step_reactive(p, pose, 10.0, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kPt);
  EXPECT_DOUBLE_EQ(o.tau, 0.0);
  EXPECT_NEAR(o.polar.r, 2.0, 1e-15);
  // Heading at the target: all translation forward, nothing sideways or turning.
  EXPECT_GT(o.twist.v_x, 0.0);
  EXPECT_NEAR(o.twist.v_y, 0.0, 1e-12);
  EXPECT_NEAR(o.twist.omega, 0.0, 1e-12);
  // First step = average of (7) over [0, h]: just below the t = 0 peak 1.02 m/s.
  EXPECT_LT(o.twist.v_x, 1.02);
  EXPECT_GT(o.twist.v_x, 1.01);
  EXPECT_DOUBLE_EQ(o.predicted_arrival_s, 4.0);
  o = step_reactive(p, pose, 14.0, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kExtended);
  EXPECT_NEAR(o.rates.v_r, clf_law(p.clf, {2.0, 0.0}).v_r, 1e-15);
  EXPECT_GT(o.arrival_slip_s, 0.0);  // late: at 2/3 m/s, 3 s after T
  EXPECT_NEAR(o.predicted_arrival_s, 4.0 + 3.0, 1e-9);
  p.controller = ReactiveController::kClf;
  o = step_reactive(p, pose, 10.0, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kClf);
}

TEST(ReactiveController, StopsInsideRStopAndResumesBeyondTwice) {
  ReactiveParams p = unlimited();
  p.r_stop = 0.05;
  ReactiveState st;
  set_reactive_target({0, 0}, 0.0, 4.0, &st);
  EXPECT_EQ(step_reactive(p, {0.06, 0, kPi}, 1.0, &st).phase, ReactivePhase::kPt);
  ReactiveOutput o = step_reactive(p, {0.04, 0, kPi}, 1.5, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kStopped);
  EXPECT_EQ(o.twist, BodyTwist{});
  EXPECT_DOUBLE_EQ(o.predicted_arrival_s, 1.5);
  EXPECT_DOUBLE_EQ(o.arrival_slip_s, 0.0);
  EXPECT_EQ(step_reactive(p, {0.09, 0, kPi}, 2.0, &st).phase, ReactivePhase::kStopped);  // hysteresis
  EXPECT_EQ(step_reactive(p, {0.11, 0, kPi}, 2.5, &st).phase, ReactivePhase::kPt);
  EXPECT_EQ(st.stopped_steps, 2);
  // r = 0 exactly with r_stop = 0 is still finite.
  p.r_stop = 0.0;
  set_reactive_target({1, 1}, 0.0, 4.0, &st);
  o = step_reactive(p, {1, 1, 0.3}, 3.999, &st);
  EXPECT_TRUE(finite(o));
  EXPECT_EQ(o.twist, BodyTwist{});
}

// Target nearly behind, measured delta jittering across the wrap (pi - e, -pi + e).
TEST(ReactiveController, HysteresisKeepsTheTurningDirectionAcrossTheWrap) {
  for (double band : {0.0, 0.1}) {
    ReactiveParams p = unlimited();
    p.delta_hysteresis = band;
    ReactiveState st;
    set_reactive_target({0, 0}, 0.0, 4.0, &st);
    int flips = 0;
    double last_sign = 0.0;
    for (int k = 0; k < 20; ++k) {
      const double jitter = (k % 2 ? 1 : -1) * 0.01;  // the robot's heading noise
      const Pose2 pose{2.0, 0.0, jitter};             // facing away: delta = ±pi -/+ 0.01
      const ReactiveOutput o = step_reactive(p, pose, 0.1 + 0.002 * k, &st);
      ASSERT_TRUE(finite(o));
      const double sign = o.rates_law.v_delta > 0 ? 1.0 : -1.0;
      if (last_sign != 0.0 && sign != last_sign) ++flips;
      last_sign = sign;
      if (band > 0) {
        EXPECT_GT(std::abs(o.delta_used), kPi - 0.02);
      }
    }
    if (band > 0) {
      EXPECT_EQ(flips, 0);
    } else {
      EXPECT_EQ(flips, 19);  // without hysteresis the law turns the other way every tick
    }
  }
}

TEST(ReactiveController, HysteresisReleasesBeyondTheBand) {
  ReactiveParams p = unlimited();
  p.delta_hysteresis = 0.1;
  ReactiveState st;
  set_reactive_target({0, 0}, 0.0, 4.0, &st);
  // Start inside the band on the + side, then the measurement moves to -pi + 0.05: still + side.
  // (Robot at (2, 0), target at the origin: delta = pi - yaw.)
  EXPECT_NEAR(step_reactive(p, {2, 0, 0.05}, 0.0, &st).delta_used, kPi - 0.05, 1e-12);
  EXPECT_NEAR(step_reactive(p, {2, 0, -0.05}, 0.002, &st).delta_used, kPi + 0.05, 1e-12);
  // Out beyond the band (-pi + 0.3): the measured side wins.
  EXPECT_NEAR(step_reactive(p, {2, 0, -0.3}, 0.004, &st).delta_used, -kPi + 0.3, 1e-12);
  EXPECT_EQ(st.delta_side, -1);
}

TEST(ReactiveController, LimitsScaleAllThreeByOneFactorAndReport) {
  ReactiveParams p;  // A1 limits: 1.0, 0.4, 1.0
  ReactiveState st;
  set_reactive_target({0, 0}, 0.0, 1.0, &st);
  const Pose2 pose{3.0, 2.0, 0.4};
  const ReactiveOutput o = step_reactive(p, pose, 0.0, &st);
  ASSERT_TRUE(o.saturated);
  ASSERT_LT(o.scale, 1.0);
  EXPECT_LE(std::abs(o.twist.v_x), p.limits.vx_max * (1 + 1e-12));
  EXPECT_LE(std::abs(o.twist.v_y), p.limits.vy_max * (1 + 1e-12));
  EXPECT_LE(std::abs(o.twist.omega), p.limits.wz_max * (1 + 1e-12));
  // One component sits at its limit, and the direction is the unlimited one.
  ReactiveState st2;
  set_reactive_target({0, 0}, 0.0, 1.0, &st2);
  ReactiveParams off = p;
  off.limits.enabled = false;
  const ReactiveOutput u = step_reactive(off, pose, 0.0, &st2);
  EXPECT_NEAR(o.twist.v_x, o.scale * u.twist.v_x, 1e-12);
  EXPECT_NEAR(o.twist.v_y, o.scale * u.twist.v_y, 1e-12);
  EXPECT_NEAR(o.twist.omega, o.scale * u.twist.omega, 1e-12);
  const double at_limit = std::max({std::abs(o.twist.v_x) / p.limits.vx_max, std::abs(o.twist.v_y) / p.limits.vy_max,
                                    std::abs(o.twist.omega) / p.limits.wz_max});
  EXPECT_NEAR(at_limit, 1.0, 1e-12);
  // The realised (v_r, v_delta) are the law's times the same factor, and the report names the slip.
  EXPECT_NEAR(o.rates.v_r, o.scale * o.rates_law.v_r, 1e-12);
  EXPECT_GT(o.predicted_arrival_s, 1.0);
  EXPECT_GT(o.arrival_slip_s, 0.0);
  EXPECT_EQ(st.saturated_steps, 1);
}

TEST(ReactiveController, NeverNaNForEdgeInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double big = 1e300;
  std::vector<Pose2> poses = {{0, 0, 0}, {1, 0, kPi}, {1, 0, -kPi}, {-1, 0, 0}, {1e-300, 0, 0}, {big, -big, 1e300},
                              {nan, 0, 0}, {0, inf, 0}, {0, 0, nan}, {2, 2, 1e17}};
  std::vector<double> times = {0.0, 2.0, std::nextafter(4.0, 0.0), 4.0 - 1e-300, 4.0, 4.0 + 1e-9, 1e300, -1e300, nan};
  for (bool limits : {false, true}) {
    for (ReactiveController c : {ReactiveController::kPtc, ReactiveController::kClf}) {
      ReactiveParams p;
      p.limits.enabled = limits;
      p.controller = c;
      p.r_stop = 0.0;
      for (const Pose2& pose : poses) {
        for (double t : times) {
          for (double T : {4.0, 1e-300, 0.0, -1.0, nan}) {
            ReactiveState st;
            set_reactive_target({0, 0}, 0.0, T, &st);
            const ReactiveOutput o = step_reactive(p, pose, t, &st);
            ASSERT_TRUE(finite(o)) << pose.x << " " << pose.y << " " << pose.yaw << " t=" << t << " T=" << T;
          }
        }
      }
    }
  }
  // Bad params (zero rate, NaN gains) give a fault and a zero command, not NaN.
  ReactiveParams bad;
  bad.control_rate_hz = 0.0;
  ReactiveState st;
  set_reactive_target({0, 0}, 0.0, 4.0, &st);
  ReactiveOutput o = step_reactive(bad, {1, 1, 0}, 0.0, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kFault);
  EXPECT_TRUE(finite(o));
  bad = ReactiveParams{};
  bad.alpha = nan;
  o = step_reactive(bad, {1, 1, 0}, 0.0, &st);
  EXPECT_EQ(o.phase, ReactivePhase::kFault);
  EXPECT_EQ(o.twist, BodyTwist{});
  EXPECT_EQ(st.faults, 2);
}

TEST(PrescribedTime, SpeedBoundFormula) {
  const PtLawParams pt;  // k_r = 0.01, m = 1
  // core/DESIGN.md D3: v_max = 1 m/s needs T >= 2.0, 4.1, 6.2 s for r0 = 1, 2, 3 m.
  EXPECT_NEAR(min_prescribed_time(pt, 1.0, 1.0), 2.0 / 0.99, 1e-12);
  EXPECT_NEAR(min_prescribed_time(pt, 2.0, 1.0), 4.0 / 0.98, 1e-12);
  EXPECT_NEAR(min_prescribed_time(pt, 3.0, 0.5), 6.0 / 0.47, 1e-12);
  EXPECT_EQ(min_prescribed_time(pt, 0.0, 1.0), 0.0);
  EXPECT_TRUE(std::isinf(min_prescribed_time(pt, 200.0, 1.0)));
}

TEST(PrescribedTime, ChosenTPutsTheFirstCommandExactlyAtALimit) {
  ReactiveParams p;
  // Target straight ahead: (6) gives v_x = -v_r, so it is the speed bound with v_max = vx_max.
  PrescribedTimeChoice c = choose_prescribed_time(p, {2.0, 0.0}, 0.5);
  ASSERT_EQ(c.status, PrescribedTimeStatus::kOk);
  EXPECT_NEAR(c.T, min_prescribed_time(p.pt, 2.0, p.limits.vx_max), 1e-9);
  // A long T_min wins.
  c = choose_prescribed_time(p, {2.0, 0.0}, 10.0);
  EXPECT_DOUBLE_EQ(c.T, 10.0);
  // Random states: along the law's solution on (4) (its closed form r0 exp(-c Phi(tau)), sampled
  // uniformly in tau, independently of the helper's own grid) the allocated command fits with the
  // chosen T, and not with a 2 % shorter T.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> r0(0.1, 10), d0(-kPi, kPi);
  auto peak_ratio = [&](const PolarState& s0, double T) {
    const int m = p.pt.m;
    const double c_r = pt_rate_constant(p.pt.k_r, m, T), c_d = pt_rate_constant(p.pt.k_delta, m, T);
    double worst = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double tau = T * k / n;
      const double phi = T / m * (std::pow(T / (T - tau), m) - 1.0);
      const PolarState s{s0.r * std::exp(-c_r * phi), s0.delta * std::exp(-c_d * phi)};
      const BodyTwist u = allocate_twist(p.alpha, s, pt_law(p.pt, T, s, tau));
      worst = std::max({worst, std::abs(u.v_x) / p.limits.vx_max, std::abs(u.v_y) / p.limits.vy_max,
                        std::abs(u.omega) / p.limits.wz_max});
    }
    return worst;
  };
  for (int i = 0; i < 300; ++i) {
    p.pt.m = 1 + i % 3;
    const PolarState s{r0(rng), d0(rng)};
    c = choose_prescribed_time(p, s, 0.1);
    ASSERT_EQ(c.status, PrescribedTimeStatus::kOk) << i;
    ASSERT_LE(peak_ratio(s, c.T), 1.0 + 1e-3) << i << " r0 " << s.r << " delta0 " << s.delta;
    if (c.T > 0.1 * 1.02) {
      ASSERT_GT(peak_ratio(s, c.T / 1.02), 1.0) << i;
    }
  }
  p.pt.m = 1;
  // k_r r0 alone above the limit: no T helps.
  c = choose_prescribed_time(p, {200.0, 0.0}, 1.0);
  EXPECT_EQ(c.status, PrescribedTimeStatus::kInfeasible);
  // Limits off: T_min.
  p.limits.enabled = false;
  EXPECT_DOUBLE_EQ(choose_prescribed_time(p, {5.0, 1.0}, 3.0).T, 3.0);
}

}  // namespace
}  // namespace ptnav
