// Tests core/control/lag_compensation.hpp: the lead c = u + tau u' on its own (ramps, resets,
// limits), and the property it exists for: the PT law (7) on a body that lags its command by a
// first-order time constant reaches its target by T when the lag is compensated, over random
// targets, headings and T (and misses it by about a centimetre without).
#include "core/control/lag_compensation.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "core/control/reactive_controller.hpp"
#include "core/planning/local_target.hpp"

namespace ptnav {
namespace {

TEST(LagCompensation, ARampGetsItsLeadAndTheFirstTickAfterAResetPassesThrough) {
  VelocityLimits off;
  off.enabled = false;
  LagCompensationState s;
  const double h = 0.002, tau = 0.15;
  // u = (0.5 t, -0.2 t, 0.1 t): the lead adds tau times the slope from the second tick on.
  for (int k = 0; k < 5; ++k) {
    const double t = k * h;
    const BodyTwist c = compensate_lag(tau, off, BodyTwist{0.5 * t, -0.2 * t, 0.1 * t}, t, &s);
    const double lead = k == 0 ? 0.0 : tau;
    EXPECT_NEAR(c.v_x, 0.5 * (t + lead), 1e-12) << k;
    EXPECT_NEAR(c.v_y, -0.2 * (t + lead), 1e-12) << k;
    EXPECT_NEAR(c.omega, 0.1 * (t + lead), 1e-12) << k;
  }
  compensate_lag_reset(&s);
  const BodyTwist jump{0.9, 0.0, 0.0};
  EXPECT_EQ(compensate_lag(tau, off, jump, 5 * h, &s), jump);  // a new target's jump: no impulse
  EXPECT_EQ(compensate_lag(0.0, off, BodyTwist{0.1, 0.1, 0.1}, 6 * h, &s), (BodyTwist{0.1, 0.1, 0.1}));  // off
  EXPECT_EQ(compensate_lag(tau, off, BodyTwist{0.3, 0.0, 0.0}, 6 * h, &s), (BodyTwist{0.3, 0.0, 0.0}));  // no time passed
}

TEST(LagCompensation, TheLeadIsScaledIntoTheLimitsByOneCommonFactor) {
  VelocityLimits lim;  // 1.0 m/s, 0.4 m/s, 1.0 rad/s
  LagCompensationState s;
  (void)compensate_lag(0.15, lim, BodyTwist{0.0, 0.0, 0.0}, 0.0, &s);
  // A step of (0.8, 0.2, 0.1) over 2 ms: the lead asks 75 times the step, far beyond v_x's limit.
  const BodyTwist c = compensate_lag(0.15, lim, BodyTwist{0.8, 0.2, 0.1}, 0.002, &s);
  EXPECT_NEAR(std::abs(c.v_x), lim.vx_max, 1e-12);
  EXPECT_NEAR(c.v_y / c.v_x, 0.25, 1e-12);  // direction kept
  EXPECT_NEAR(c.omega / c.v_x, 0.125, 1e-12);
  EXPECT_LE(std::abs(c.v_y), lim.vy_max);
}

// The PT law driving a body whose twist follows the command with a first-order lag tau_body
// (the kinematic backend's model); r at the first tick at or after T.
double r_at_T_on_a_lagging_body(const ReactiveParams& params, double tau_body, const Pose2& start,
                                const Eigen::Vector2d& target, double T, const BodyTwist& v0 = {}) {
  const double h = 1.0 / params.control_rate_hz;
  ReactiveState st;
  set_reactive_target(target, 0.0, T, &st);
  LagCompensationState lag;
  Pose2 p = start;
  BodyTwist v = v0;
  const double a = 1.0 - std::exp(-h / tau_body);
  for (int k = 0;; ++k) {
    const double t = k * h;
    if (t >= T - 1e-9) return std::hypot(target.x() - p.x, target.y() - p.y);
    const ReactiveOutput o = step_reactive(params, p, t, &st);
    const BodyTwist c = compensate_lag(params.lag_compensation_s, params.limits, o.twist, t, &lag);
    v.v_x += a * (c.v_x - v.v_x);
    v.v_y += a * (c.v_y - v.v_y);
    v.omega += a * (c.omega - v.omega);
    const double yaw_mid = p.yaw + 0.5 * v.omega * h;
    p.x += (std::cos(yaw_mid) * v.v_x - std::sin(yaw_mid) * v.v_y) * h;
    p.y += (std::sin(yaw_mid) * v.v_x + std::cos(yaw_mid) * v.v_y) * h;
    p.yaw += v.omega * h;
  }
}

// 300 random local targets as the navigator sets them on a plan ahead: 0.3-1.5 m away within
// pi/4 of the heading, the body moving at up to 0.3 m/s as the target is set, T the smallest that
// keeps the law's first command within 0.8 of every A1 limit (at least 2 s), on a body with the
// kinematic backend's 0.15 s lag; r_stop 4 mm, so that r(T) shows the lag rather than the stop band.
// Measured: compensated mean 1.2 mm, max 2.8 mm; uncompensated mean 8.6 mm, max 26.2 mm.
TEST(LagCompensation, ThePtLawOnALaggingBodyArrivesByTWhenTheLagIsCompensated) {
  ReactiveParams params;
  params.r_stop = 0.004;
  const double tau = 0.15;
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> r0(0.3, 1.5), ang(-std::numbers::pi, std::numbers::pi), speed(0.0, 0.3);
  double sum_with = 0.0, sum_without = 0.0, max_with = 0.0, max_without = 0.0;
  int n = 0;
  for (int i = 0; i < 300; ++i) {
    const Pose2 start{0.0, 0.0, ang(rng)};
    const double d = r0(rng), b = start.yaw + 0.25 * ang(rng);
    const Eigen::Vector2d target(d * std::cos(b), d * std::sin(b));
    const double T = body_prescribed_time(params, 0.8, start, target, 2.0);
    const double vs = speed(rng), vb = ang(rng);
    const BodyTwist v0{vs * std::cos(vb), 0.4 * vs * std::sin(vb), 0.0};
    ReactiveParams with = params, without = params;
    with.lag_compensation_s = tau;
    without.lag_compensation_s = 0.0;
    const double rw = r_at_T_on_a_lagging_body(with, tau, start, target, T, v0);
    const double ro = r_at_T_on_a_lagging_body(without, tau, start, target, T, v0);
    sum_with += rw;
    sum_without += ro;
    max_with = std::max(max_with, rw);
    max_without = std::max(max_without, ro);
    ++n;
    EXPECT_LT(rw, 0.005) << "case " << i << ": r0 " << d << " m, T " << T << " s";
  }
  std::printf("r(T) on a 0.15 s lag: compensated mean %.4f max %.4f m; uncompensated mean %.4f max %.4f m (n = %d)\n",
              sum_with / n, max_with, sum_without / n, max_without, n);
  // Without the lead the same targets are missed by several times as much: the lag is the cause.
  EXPECT_GT(sum_without, 3.0 * sum_with);
  EXPECT_GT(max_without, 0.015);
}

}  // namespace
}  // namespace ptnav
