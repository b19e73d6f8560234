// Tests app/backends/a1/a1_link_supervisor.hpp with an injected clock: the state timeout, link
// loss, the command TTL, tilt, the protocol-mismatch latch, arming, the deadband, clamping and
// slew, and the two e-stop levels (SETTLE never damps straight from walking).
#include "app/backends/a1/a1_link_supervisor.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "app/backends/a1/a1_protocol.hpp"

namespace ptnav::app::a1 {
namespace {

constexpr double kDt = 0.002;

// Runs ticks from *t for `duration` with states every tick (if `feed`) and the command refreshed.
LinkOutput run_for(A1LinkSupervisor* s, double* t, double duration, bool feed, const VelocityCommand& c) {
  LinkOutput out;
  const double end = *t + duration;
  while (*t < end - 1e-12) {
    *t += kDt;
    if (feed) s->on_state(*t, 0.0, 0.0);
    s->set_command(*t, c);
    out = s->tick(*t);
  }
  return out;
}

A1LinkSupervisor walking(double* t, const A1LinkParams& p = {}) {
  A1LinkSupervisor s(p, 0.0);
  s.on_state(*t, 0, 0);
  s.arm(*t);
  (void)run_for(&s, t, 1.0, true, VelocityCommand{0.3, 0.0, 0.0});
  return s;
}

TEST(A1LinkSupervisor, NoWalkBeforeStateAndBeforeArming) {
  A1LinkSupervisor s({}, 0.0);
  double t = 0;
  s.arm(t);  // armed, but no state yet
  for (int i = 0; i < 100; ++i) {
    t += kDt;
    s.set_command(t, {0.3, 0, 0});
    const LinkOutput o = s.tick(t);
    EXPECT_EQ(o.mode, 0);
    EXPECT_FALSE(o.moving());
  }
  A1LinkSupervisor d({}, 0.0);
  t = 0;
  const LinkOutput o = run_for(&d, &t, 0.5, true, {0.3, 0, 0});  // states, never armed
  EXPECT_EQ(o.mode, 0);
  EXPECT_FALSE(o.moving());
}

TEST(A1LinkSupervisor, WalksClampedAndSlewLimited) {
  A1LinkParams p;
  A1LinkSupervisor s(p, 0.0);
  double t = 0;
  s.on_state(t, 0, 0);
  s.arm(t);
  double prev = 0;
  for (int i = 0; i < 500; ++i) {
    t += kDt;
    s.on_state(t, 0, 0);
    s.set_command(t, {2.0, -2.0, 5.0});
    const LinkOutput o = s.tick(t);
    EXPECT_LE(std::abs(o.v_x), p.vx_max + 1e-12);
    EXPECT_LE(std::abs(o.v_y), p.vy_max + 1e-12);
    EXPECT_LE(std::abs(o.yaw_speed), p.yaw_speed_max + 1e-12);
    EXPECT_LE(std::abs(o.v_x - prev), p.accel_max * kDt + 1e-12);
    prev = o.v_x;
    if (o.moving()) EXPECT_EQ(o.mode, 2);
  }
  const LinkOutput o = s.tick(t);
  EXPECT_DOUBLE_EQ(o.v_x, p.vx_max);
  EXPECT_DOUBLE_EQ(o.v_y, -p.vy_max);
  EXPECT_DOUBLE_EQ(o.yaw_speed, p.yaw_speed_max);
}

TEST(A1LinkSupervisor, DeadbandStands) {
  double t = 0;
  A1LinkSupervisor s = walking(&t);
  const LinkOutput o = run_for(&s, &t, 1.0, true, {0.005, 0.0, 0.01});
  EXPECT_EQ(o.mode, 1);
  EXPECT_FALSE(o.moving());
}

TEST(A1LinkSupervisor, SilenceZeroesWithinOneTickAfterTheTimeoutAndLatches) {
  A1LinkParams p;
  double t = 0;
  A1LinkSupervisor s = walking(&t, p);
  const double last_state = t;
  // no more states: still walking up to 50 ms, zero in the first tick after
  double first_zero = -1;
  for (int i = 0; i < 100; ++i) {
    t += kDt;
    s.set_command(t, {0.3, 0, 0});
    const LinkOutput o = s.tick(t);
    if (!o.moving() && first_zero < 0) first_zero = t;
    if (first_zero >= 0) EXPECT_FALSE(o.moving());
  }
  ASSERT_GE(first_zero, 0);
  EXPECT_GT(first_zero - last_state, p.state_timeout_s);
  EXPECT_LE(first_zero - last_state, p.state_timeout_s + kDt + 1e-9);
  EXPECT_TRUE(s.status().latched & kStopStateTimeout);
  EXPECT_FALSE(s.status().latched & kStopLinkLost);
  // the state returns: still held (latched) until reset and re-arm
  LinkOutput o = run_for(&s, &t, 0.2, true, {0.3, 0, 0});
  EXPECT_FALSE(o.moving());
  EXPECT_TRUE(s.reset(t));
  o = run_for(&s, &t, 0.1, true, {0.3, 0, 0});
  EXPECT_FALSE(o.moving());  // reset disarms
  s.arm(t);
  o = run_for(&s, &t, 0.5, true, {0.3, 0, 0});
  EXPECT_TRUE(o.moving());
}

TEST(A1LinkSupervisor, LinkLostAfterOneSecond) {
  double t = 0;
  A1LinkSupervisor s = walking(&t);
  (void)run_for(&s, &t, 0.99, false, {0.3, 0, 0});
  EXPECT_FALSE(s.status().latched & kStopLinkLost);
  (void)run_for(&s, &t, 0.02, false, {0.3, 0, 0});
  EXPECT_TRUE(s.status().latched & kStopLinkLost);
  EXPECT_FALSE(s.reset(t));  // cannot reset while silent
}

TEST(A1LinkSupervisor, NoFirstStateMeansLinkLostAfterTheConnectTimeout) {
  A1LinkParams p;
  A1LinkSupervisor s(p, 10.0);
  EXPECT_EQ(s.tick(10.0 + p.connect_timeout_s - 0.01).mode, 0);
  EXPECT_FALSE(s.status().latched & kStopLinkLost);
  (void)s.tick(10.0 + p.connect_timeout_s + 0.01);
  EXPECT_TRUE(s.status().latched & kStopLinkLost);
}

TEST(A1LinkSupervisor, StaleCommandZeroes) {
  A1LinkParams p;
  double t = 0;
  A1LinkSupervisor s = walking(&t, p);
  const double last_cmd = t;
  double first_zero = -1;
  for (int i = 0; i < 200; ++i) {
    t += kDt;
    s.on_state(t, 0, 0);
    const LinkOutput o = s.tick(t);  // the navigator went quiet
    if (!o.moving() && first_zero < 0) first_zero = t;
  }
  ASSERT_GE(first_zero, 0);
  EXPECT_LE(first_zero - last_cmd, p.command_ttl_s + kDt + 1e-9);
  EXPECT_TRUE(s.status().latched & kStopCommandStale);
}

TEST(A1LinkSupervisor, TiltStops) {
  for (const auto& [roll, pitch] : {std::pair{0.95, 0.0}, std::pair{-0.95, 0.0}, std::pair{0.0, 1.35}, std::pair{0.0, -1.35},
                                    std::pair{std::nan(""), 0.0}}) {
    double t = 0;
    A1LinkSupervisor s = walking(&t);
    t += kDt;
    s.on_state(t, roll, pitch);
    EXPECT_FALSE(s.tick(t).moving()) << roll << " " << pitch;
    EXPECT_TRUE(s.status().latched & kStopTilt);
  }
  double t = 0;
  A1LinkSupervisor s = walking(&t);
  t += kDt;
  s.on_state(t, 0.85, 1.25);  // inside the limits
  EXPECT_TRUE(s.tick(t).moving());
}

TEST(A1LinkSupervisor, RunOfRejectsIsAMismatchAndScatteredOnesAreNot) {
  A1LinkParams p;
  // scattered rejects (1 in 3) never latch
  {
    double t = 0;
    A1LinkSupervisor s = walking(&t, p);
    for (int i = 0; i < 1000; ++i) {
      t += kDt;
      if (i % 3 == 0) s.on_reject(t); else s.on_state(t, 0, 0);
      s.set_command(t, {0.3, 0, 0});
      EXPECT_TRUE(s.tick(t).moving());
    }
    EXPECT_EQ(s.status().latched, kStopNone);
  }
  // only rejects from the start: mode 2 is never sent
  {
    A1LinkSupervisor s(p, 0.0);
    s.arm(0.0);
    double t = 0;
    for (int i = 0; i < 400; ++i) {
      t += kDt;
      s.on_reject(t);
      s.set_command(t, {0.3, 0, 0});
      EXPECT_NE(s.tick(t).mode, 2);
    }
    EXPECT_TRUE(s.status().latched & kStopMismatch);
  }
}

TEST(A1LinkSupervisor, EstopStopStandsAndLatches) {
  double t = 0;
  A1LinkSupervisor s = walking(&t);
  s.estop(t, EstopLevel::kStop);
  t += kDt;
  s.on_state(t, 0, 0);
  const LinkOutput o = s.tick(t);
  EXPECT_FALSE(o.moving());
  EXPECT_EQ(o.mode, 0);
  s.arm(t);  // ignored while latched
  EXPECT_FALSE(run_for(&s, &t, 0.2, true, {0.3, 0, 0}).moving());
}

TEST(A1LinkSupervisor, SettleStandsThenLiesDownThenDamps) {
  A1LinkParams p;
  double t = 0;
  A1LinkSupervisor s = walking(&t, p);
  const double t_estop = t;
  s.estop(t, EstopLevel::kSettle);
  int prev_mode = 2;
  bool saw_down = false, saw_damping = false;
  for (int i = 0; i < 2000; ++i) {
    t += kDt;
    s.on_state(t, 0, 0);
    s.set_command(t, {0.3, 0, 0});
    const LinkOutput o = s.tick(t);
    EXPECT_FALSE(o.moving());
    if (o.mode == 7) {
      EXPECT_TRUE(prev_mode == 5 || prev_mode == 7) << "damping straight after mode " << prev_mode;
      saw_damping = true;
    }
    if (o.mode == 5) {
      EXPECT_GE(t - t_estop, p.settle_stand_s - 1e-9);
      saw_down = true;
    }
    prev_mode = o.mode;
  }
  EXPECT_TRUE(saw_down);
  EXPECT_TRUE(saw_damping);
}

// Property: over random event sequences, mode 2 never goes out while any stop is latched, before
// the first state, or while disarmed; |v| never exceeds the limits.
TEST(A1LinkSupervisor, RandomEventsNeverWalkWhenHeld) {
  A1LinkParams p;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int run = 0; run < 20; ++run) {
    A1LinkSupervisor s(p, 0.0);
    double t = 0;
    for (int i = 0; i < 3000; ++i) {
      t += kDt;
      const double r = u(rng);
      if (r < 0.85) s.on_state(t, (u(rng) - 0.5) * 0.2, 0.0);
      else if (r < 0.9) s.on_reject(t);
      if (u(rng) < 0.9) s.set_command(t, {(u(rng) - 0.5) * 3, (u(rng) - 0.5) * 3, (u(rng) - 0.5) * 3});
      if (u(rng) < 0.01) s.arm(t);
      if (u(rng) < 0.002) s.disarm(t);
      if (u(rng) < 0.002) (void)s.reset(t);
      const LinkStatus before = s.status();
      const LinkOutput o = s.tick(t);
      const LinkStatus& after = s.status();
      if (o.mode == 2) {
        EXPECT_TRUE(after.have_state && after.armed && after.latched == kStopNone);
        EXPECT_LE(t - after.last_state_t, p.state_timeout_s + 1e-9);
      } else {
        EXPECT_FALSE(o.moving());
      }
      EXPECT_LE(std::abs(o.v_x), p.vx_max + 1e-12);
      EXPECT_LE(std::abs(o.v_y), p.vy_max + 1e-12);
      (void)before;
    }
  }
}

}  // namespace
}  // namespace ptnav::app::a1
