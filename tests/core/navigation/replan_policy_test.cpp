// Tests core/navigation/replan_policy.hpp: a plan is made without a trajectory (new goal / no
// plan), kept while it is clear, and remade when it is blocked or the robot strays from it.
#include "core/navigation/replan_policy.hpp"

#include <gtest/gtest.h>

#include "tests/core/planning/disc_map.hpp"

namespace ptnav {
namespace {

Trajectory straight(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed) {
  const Eigen::Vector2d d = to - from;
  Trajectory t;
  t.pieces.push_back(constant_acceleration_piece(from, speed * d.normalized(), Eigen::Vector2d::Zero(), d.norm() / speed));
  return t;
}

TEST(ReplanPolicy, PlansWithoutATrajectory) {
  const testing::DiscMap m;
  const LocalTargetParams p;
  EXPECT_EQ(decide_replan(p, m, Trajectory{}, 0.0, {0, 0}, {5, 0}, true), (ReplanDecision{true, "new goal"}));
  EXPECT_EQ(decide_replan(p, m, Trajectory{}, 3.0, {0, 0}, {5, 0}, false), (ReplanDecision{true, "no plan"}));
}

TEST(ReplanPolicy, KeepsAClearPlanAndReplansABlockedOrStrayedOne) {
  testing::DiscMap m;
  const LocalTargetParams p;
  Trajectory tr = straight({0, 0}, {10, 0}, 1.0);
  tr.start_time = 50.0;
  // Clear and on track at sim time 52 (trajectory time 2): keep.
  EXPECT_EQ(decide_replan(p, m, tr, 52.0, {2, 0}, {10, 0}, false), ReplanDecision{});
  // Off the plan by more than max_deviation.
  const ReplanDecision off = decide_replan(p, m, tr, 52.0, {2, 0.5}, {10, 0}, false);
  EXPECT_TRUE(off.replan);
  EXPECT_EQ(off.reason, "deviated");
  // A new obstacle on the rest of the plan.
  m.discs.push_back({Eigen::Vector2d(5, 0), 0.3});
  const ReplanDecision blocked = decide_replan(p, m, tr, 52.0, {2, 0}, {10, 0}, false);
  EXPECT_TRUE(blocked.replan);
  EXPECT_EQ(blocked.reason, "plan_blocked");
  // The goal moved away from the trajectory's end.
  const ReplanDecision moved = decide_replan(p, testing::DiscMap{}, tr, 52.0, {2, 0}, {10, 3}, false);
  EXPECT_TRUE(moved.replan);
  EXPECT_EQ(moved.reason, "goal_changed");
}

}  // namespace
}  // namespace ptnav
