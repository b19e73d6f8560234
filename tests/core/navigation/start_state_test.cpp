// Tests core/navigation/start_state.hpp: nearest_free on a disc map (the nearest free point, on
// the first ring that has one), and each branch of the start-state rule.
#include "core/navigation/start_state.hpp"

#include <gtest/gtest.h>

#include "tests/core/planning/disc_map.hpp"

namespace ptnav {
namespace {

testing::DiscMap one_disc() {
  testing::DiscMap m;
  m.discs.push_back({Eigen::Vector2d(5, 5), 0.2});  // blocked within 0.5 m of (5, 5)
  return m;
}

TEST(NearestFree, FindsTheFirstFreeRingAroundABlockedPoint) {
  const testing::DiscMap m = one_disc();
  for (const Eigen::Vector2d p : {Eigen::Vector2d(5, 5), Eigen::Vector2d(5.3, 5.0), Eigen::Vector2d(4.8, 5.2)}) {
    Eigen::Vector2d q;
    ASSERT_TRUE(nearest_free(m, p, 0.6, &q));
    EXPECT_FALSE(m.in_collision(q));
    // No free point on a smaller ring: q is at most a ring (0.1 m) further than the free boundary.
    const double needed = 0.5 - (p - Eigen::Vector2d(5, 5)).norm();
    EXPECT_GE((q - p).norm(), needed - 1e-9);
    EXPECT_LE((q - p).norm(), needed + 0.1 + 1e-9);
  }
}

TEST(NearestFree, FalseWhenNothingIsFreeWithinTheRadius) {
  const testing::DiscMap m = one_disc();
  Eigen::Vector2d q(-1, -1);
  EXPECT_FALSE(nearest_free(m, Eigen::Vector2d(5, 5), 0.4, &q));
  EXPECT_EQ(q, Eigen::Vector2d(-1, -1));
}

TEST(PlanStartState, PredictsThePositionAfterTheLatencyAtAClampedSpeed) {
  const testing::DiscMap m = one_disc();
  const PlanStart s = plan_start_state(m, Eigen::Vector2d(1, 1), Eigen::Vector2d(2.0, 0.0), 0.1, 0.5);
  EXPECT_EQ(s.status, PlanStartStatus::kOk);
  EXPECT_TRUE(s.velocity.isApprox(Eigen::Vector2d(0.5, 0.0)));
  EXPECT_TRUE(s.position.isApprox(Eigen::Vector2d(1.05, 1.0)));
}

TEST(PlanStartState, FallsBackToTheRobotThenToTheNearestFreePointAtRest) {
  const testing::DiscMap m = one_disc();
  // Predicted point blocked, robot free: the robot's position, its velocity kept.
  const PlanStart a = plan_start_state(m, Eigen::Vector2d(4.4, 5.0), Eigen::Vector2d(0.5, 0.0), 0.4, 0.5);
  EXPECT_EQ(a.status, PlanStartStatus::kOk);
  EXPECT_EQ(a.position, Eigen::Vector2d(4.4, 5.0));
  EXPECT_EQ(a.velocity, Eigen::Vector2d(0.5, 0.0));
  // Both blocked (pushed into the safety zone): the nearest free point, at rest.
  const PlanStart b = plan_start_state(m, Eigen::Vector2d(4.7, 5.0), Eigen::Vector2d(0.5, 0.0), 0.1, 0.5);
  EXPECT_EQ(b.status, PlanStartStatus::kOk);
  EXPECT_FALSE(m.in_collision(b.position));
  EXPECT_LE((b.position - Eigen::Vector2d(4.7, 5.0)).norm(), 0.6 + 1e-9);
  EXPECT_EQ(b.velocity, Eigen::Vector2d::Zero());
  // Deep inside with a small search radius: no start.
  const PlanStart c = plan_start_state(m, Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d::Zero(), 0.1, 0.5, 0.3);
  EXPECT_EQ(c.status, PlanStartStatus::kNoFreePoint);
}

}  // namespace
}  // namespace ptnav
