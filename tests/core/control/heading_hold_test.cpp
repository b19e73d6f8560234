// Tests core/control/heading_hold.hpp: the hold's yaw rate (proportional, saturated, wrapped) and
// the translation scaled by cos² of the heading error (turn before walking on).
#include "core/control/heading_hold.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

TEST(HeadingHold, OnHeadingKeepsTheTranslationAndStopsTurning) {
  const BodyTwist u{0.3, -0.1, 0.7};
  const BodyTwist h = hold_heading(HeadingHoldParams{}, 1.2, 1.2, u);
  EXPECT_DOUBLE_EQ(h.v_x, 0.3);
  EXPECT_DOUBLE_EQ(h.v_y, -0.1);
  EXPECT_DOUBLE_EQ(h.omega, 0.0);  // the law's own omega is replaced
}

TEST(HeadingHold, ProportionalThenSaturatedYawRate) {
  const HeadingHoldParams p{2.0, 1.0};
  EXPECT_NEAR(hold_heading(p, 0.2, 0.0, {}).omega, 0.4, 1e-12);
  EXPECT_NEAR(hold_heading(p, -0.2, 0.0, {}).omega, -0.4, 1e-12);
  EXPECT_DOUBLE_EQ(hold_heading(p, 1.0, 0.0, {}).omega, 1.0);
  EXPECT_DOUBLE_EQ(hold_heading(p, -1.0, 0.0, {}).omega, -1.0);
}

TEST(HeadingHold, TheErrorIsWrappedToTheShortWayRound) {
  const HeadingHoldParams p{2.0, 10.0};
  // From yaw 3.0 to heading −3.0 is +0.283 rad (through ±π), not −6 rad.
  EXPECT_NEAR(hold_heading(p, -3.0, 3.0, {}).omega, 2.0 * (2 * M_PI - 6.0), 1e-9);
}

TEST(HeadingHold, TurnsBeforeWalkingOn) {
  const BodyTwist u{0.4, 0.2, 0.0};
  const HeadingHoldParams p;
  const BodyTwist h = hold_heading(p, 0.5, 0.0, u);
  const double c2 = std::cos(0.5) * std::cos(0.5);
  EXPECT_NEAR(h.v_x, 0.4 * c2, 1e-12);
  EXPECT_NEAR(h.v_y, 0.2 * c2, 1e-12);
  // Facing away by more than 90°: no translation at all.
  const BodyTwist back = hold_heading(p, 2.0, 0.0, u);
  EXPECT_DOUBLE_EQ(back.v_x, 0.0);
  EXPECT_DOUBLE_EQ(back.v_y, 0.0);
}

}  // namespace
}  // namespace ptnav
