// Tests app/supervision/operator_supervisor.hpp with an injected clock: the heartbeat (a missed
// check-in for 1 s latches STOP), the lease (one controlling page; taking a fresh lease needs
// force), arming, and e-stops latched until the lease holder resets them.
#include "app/supervision/operator_supervisor.hpp"

#include <random>

#include <gtest/gtest.h>

namespace ptnav::app::supervision {
namespace {

OperatorParams params() { return OperatorParams{}; }  // 1 s timeout, 0.25 s check-ins, arm from page

TEST(OperatorSupervisor, StandsUntilTheHolderArms) {
  OperatorSupervisor s(params(), 0.0);
  EXPECT_EQ(s.gate(), GateLevel::kStand);
  EXPECT_EQ(s.arm(0.1, "").status, OperatorStatus::kNoLease);
  const OperatorResult take = s.lease_take(0.1, "tab-a", false);
  ASSERT_TRUE(take.ok());
  EXPECT_FALSE(take.lease.empty());
  EXPECT_EQ(s.arm(0.2, "not-the-lease").status, OperatorStatus::kNoLease);
  ASSERT_TRUE(s.arm(0.2, take.lease).ok());
  EXPECT_EQ(s.gate(), GateLevel::kWalk);
  ASSERT_TRUE(s.disarm(0.3, take.lease).ok());
  EXPECT_EQ(s.gate(), GateLevel::kStand);
}

TEST(OperatorSupervisor, WithoutArmFromPageTheRobotStartsArmed) {
  OperatorParams p = params();
  p.arm_from_page = false;
  OperatorSupervisor s(p, 0.0);
  EXPECT_EQ(s.gate(), GateLevel::kWalk);
  // nobody holds the lease: no heartbeat is owed
  EXPECT_FALSE(s.tick(100.0));
  EXPECT_EQ(s.gate(), GateLevel::kWalk);
}

TEST(OperatorSupervisor, AMissedCheckInForOneSecondLatchesStop) {
  OperatorSupervisor s(params(), 0.0);
  const std::string lease = s.lease_take(0.0, "tab-a", false).lease;
  ASSERT_TRUE(s.arm(0.0, lease).ok());
  // check-ins every 0.25 s keep it walking for a minute
  for (double t = 0.25; t <= 60.0; t += 0.25) {
    ASSERT_TRUE(s.heartbeat(t, lease).ok());
    EXPECT_FALSE(s.tick(t + 0.2));
    ASSERT_EQ(s.gate(), GateLevel::kWalk) << "t " << t;
  }
  // then the page goes quiet at 60 s: still walking at 61.0 s, stopped just after
  EXPECT_FALSE(s.tick(61.0));
  EXPECT_EQ(s.gate(), GateLevel::kWalk);
  EXPECT_TRUE(s.tick(61.001));
  EXPECT_EQ(s.gate(), GateLevel::kStop);
  EXPECT_TRUE(s.state().stale);
  EXPECT_NE(s.state().stop_cause.find("heartbeat"), std::string::npos) << s.state().stop_cause;
  // latched: a late check-in does not undo it, nor does arming
  ASSERT_TRUE(s.heartbeat(61.2, lease).ok());
  EXPECT_EQ(s.gate(), GateLevel::kStop);
  EXPECT_EQ(s.arm(61.3, lease).status, OperatorStatus::kLatched);
  // the holder resets: standing, then armed again
  ASSERT_TRUE(s.reset_stop(61.4, lease).ok());
  EXPECT_EQ(s.gate(), GateLevel::kStand);
  ASSERT_TRUE(s.arm(61.5, lease).ok());
  EXPECT_EQ(s.gate(), GateLevel::kWalk);
}

TEST(OperatorSupervisor, HeartbeatStopHoldsOverRandomCheckInSchedules) {
  // property: whatever the check-in gaps, the robot walks only while the newest check-in is at
  // most 1 s old (watchdog ticks every 20 ms)
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> gap(0.05, 1.3);
  for (int run = 0; run < 50; ++run) {
    OperatorSupervisor s(params(), 0.0);
    const std::string lease = s.lease_take(0.0, "tab", false).lease;
    ASSERT_TRUE(s.arm(0.0, lease).ok());
    double last = 0.0, next = gap(rng);
    for (double t = 0.0; t < 20.0; t += 0.02) {
      if (t >= next && s.gate() == GateLevel::kWalk) {
        (void)s.heartbeat(t, lease);
        last = t;
        next = t + gap(rng);
      }
      s.tick(t);
      if (s.gate() == GateLevel::kWalk) {
        ASSERT_LE(t - last, 1.0 + 1e-9) << "run " << run << " t " << t;
      }
      if (t - last > 1.0 + 0.02) {
        ASSERT_EQ(s.gate(), GateLevel::kStop) << "run " << run << " t " << t;
      }
    }
  }
}

TEST(OperatorSupervisor, OnePageControlsOthersMustConfirmToTakeOver) {
  OperatorSupervisor s(params(), 0.0);
  const std::string a = s.lease_take(0.0, "tab-a", false).lease;
  ASSERT_TRUE(s.arm(0.0, a).ok());
  // tab-b watches read-only: it cannot arm, disarm, reset or release
  const OperatorResult b_try = s.lease_take(0.1, "tab-b", false);
  EXPECT_EQ(b_try.status, OperatorStatus::kLeaseHeld);
  EXPECT_NE(b_try.error.find("tab-a"), std::string::npos) << b_try.error;
  EXPECT_EQ(s.disarm(0.1, "").status, OperatorStatus::kNoLease);
  EXPECT_EQ(s.lease_release(0.1, "lease-9-tab-b").status, OperatorStatus::kNoLease);
  EXPECT_EQ(s.gate(), GateLevel::kWalk);
  // with the confirm it takes over; the robot stands for the new operator; a's lease is dead
  const OperatorResult b = s.lease_take(0.2, "tab-b", true);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(s.state().holder, "tab-b");
  EXPECT_EQ(s.gate(), GateLevel::kStand);
  EXPECT_EQ(s.heartbeat(0.3, a).status, OperatorStatus::kNoLease);
  EXPECT_EQ(s.arm(0.3, a).status, OperatorStatus::kNoLease);
  ASSERT_TRUE(s.arm(0.3, b.lease).ok());
  // released: free for anyone, robot standing
  ASSERT_TRUE(s.lease_release(0.4, b.lease).ok());
  EXPECT_EQ(s.gate(), GateLevel::kStand);
  EXPECT_TRUE(s.lease_take(0.5, "tab-a", false).ok());
}

TEST(OperatorSupervisor, AStaleLeaseCanBeTakenWithoutConfirm) {
  OperatorSupervisor s(params(), 0.0);
  (void)s.lease_take(0.0, "tab-a", false);
  s.tick(1.5);
  EXPECT_TRUE(s.state().stale);
  EXPECT_TRUE(s.lease_take(1.6, "tab-b", false).ok());
  EXPECT_EQ(s.state().holder, "tab-b");
}

TEST(OperatorSupervisor, StopsLatchUntilTheHolderResets) {
  OperatorSupervisor s(params(), 0.0);
  const std::string a = s.lease_take(0.0, "tab-a", false).lease;
  ASSERT_TRUE(s.arm(0.0, a).ok());
  // any page may stop the robot, without a lease
  ASSERT_TRUE(s.estop(0.5, GateLevel::kStop, "e-stop from a watching page").ok());
  EXPECT_EQ(s.gate(), GateLevel::kStop);
  // SETTLE outranks STOP; STOP after SETTLE keeps SETTLE
  ASSERT_TRUE(s.estop(0.6, GateLevel::kSettle, "settle").ok());
  ASSERT_TRUE(s.estop(0.7, GateLevel::kStop, "again").ok());
  EXPECT_EQ(s.gate(), GateLevel::kSettle);
  EXPECT_EQ(s.state().stop_cause, "settle");
  // only the holder resets; checking in and arming do not
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(s.heartbeat(0.8 + 0.1 * i, a).ok());
  EXPECT_EQ(s.reset_stop(1.8, "").status, OperatorStatus::kNoLease);
  EXPECT_EQ(s.reset_stop(1.8, "lease-1-tab-b").status, OperatorStatus::kNoLease);
  EXPECT_EQ(s.arm(1.8, a).status, OperatorStatus::kLatched);
  EXPECT_EQ(s.gate(), GateLevel::kSettle);
  ASSERT_TRUE(s.reset_stop(1.9, a).ok());
  EXPECT_EQ(s.gate(), GateLevel::kStand);
  EXPECT_EQ(s.state().resets, 1u);
  EXPECT_THROW((void)s.estop(2.0, GateLevel::kWalk, "x"), std::invalid_argument);
}

TEST(OperatorSupervisor, RefusesAHeartbeatPeriodAboveATimeoutThird) {
  OperatorParams p;
  p.heartbeat_period_s = 0.5;
  EXPECT_THROW(OperatorSupervisor(p, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ptnav::app::supervision
