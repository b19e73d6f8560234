// Tests core/navigation/target_rule.hpp: the target is kept until reached, renewed on a new plan,
// the goal held once it is the target; on narrow terrain renewed at arrival (or every retarget
// period in the periodic mode) with the corridor's heading.
#include "core/navigation/target_rule.hpp"

#include <cmath>

#include "core/control/reactive_laws.hpp"

#include "core/navigation/line_up_aim.hpp"

#include <gtest/gtest.h>

#include "tests/core/navigation/corridor_fixtures.hpp"
#include "tests/core/planning/disc_map.hpp"

namespace ptnav {
namespace {

Trajectory straight(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed) {
  const Eigen::Vector2d d = to - from;
  Trajectory t;
  t.pieces.push_back(constant_acceleration_piece(from, speed * d.normalized(), Eigen::Vector2d::Zero(), d.norm() / speed));
  return t;
}

TargetRuleParams rule() {
  TargetRuleParams r;
  r.law_limits.v_max = 1.0;
  return r;
}

TEST(TargetRule, LookAheadTargetKeptUntilReachedAndRenewedOnANewPlan) {
  TargetRuleParams r = rule();
  r.local.renew_at_T = false;  // renewed at arrival too (the rule before issue 14's promise rule)
  Trajectory tr = straight({0, 0}, {10, 0}, 0.5);
  tr.start_time = 10.0;
  const NavTarget a = next_nav_target(r, nullptr, tr, 12.0, Eigen::Vector3d(1, 0, 0), NavTarget{}, true);
  ASSERT_TRUE(a.valid);
  EXPECT_TRUE(a.target_W.isApprox(tr.position(2.0 + r.local.look_ahead)));
  EXPECT_DOUBLE_EQ(a.t0, 12.0);
  EXPECT_FALSE(a.has_heading);
  // Not reached yet: the same target.
  EXPECT_EQ(next_nav_target(r, nullptr, tr, 12.5, Eigen::Vector3d(1.2, 0, 0), a, false), a);
  // A new plan: a new target from now.
  const NavTarget b = next_nav_target(r, nullptr, tr, 12.5, Eigen::Vector3d(1.2, 0, 0), a, true);
  EXPECT_DOUBLE_EQ(b.t0, 12.5);
  // Reached (within reach_radius): the next one.
  const NavTarget c = next_nav_target(r, nullptr, tr, 12.6, Eigen::Vector3d(a.target_W.x(), 0, 0), a, false);
  EXPECT_GT(c.target_W.x(), a.target_W.x());
  // Time is up (t >= t0 + T): the next one.
  const NavTarget d = next_nav_target(r, nullptr, tr, a.t0 + a.T, Eigen::Vector3d(1.5, 0, 0), a, false);
  EXPECT_DOUBLE_EQ(d.t0, a.t0 + a.T);
}

// local_target.renew_at_T: an open-terrain target is held through its whole prescribed window,
// even once the robot is on it, so that r(T) is observed for every target; only T or a new plan
// renews it.
TEST(TargetRule, OpenTerrainTargetIsHeldUntilItsPrescribedTime) {
  TargetRuleParams r = rule();
  r.local.renew_at_T = true;
  Trajectory tr = straight({0, 0}, {10, 0}, 0.5);
  const NavTarget a = next_nav_target(r, nullptr, tr, 2.0, Eigen::Vector3d(1, 0, 0), NavTarget{}, true);
  ASSERT_TRUE(a.valid);
  ASSERT_FALSE(a.final);
  ASSERT_GT(a.T, 0.2);
  // On the target before T: still the same target (the law keeps r at 0 until T).
  const Eigen::Vector3d on(a.target_W.x(), a.target_W.y(), 0.0);
  EXPECT_EQ(next_nav_target(r, nullptr, tr, a.t0 + 0.5 * a.T, on, a, false), a);
  EXPECT_EQ(next_nav_target(r, nullptr, tr, a.t0 + a.T - 1e-3, on, a, false), a);
  // At T: the next target, from T.
  const NavTarget b = next_nav_target(r, nullptr, tr, a.t0 + a.T, on, a, false);
  ASSERT_TRUE(b.valid);
  EXPECT_DOUBLE_EQ(b.t0, a.t0 + a.T);
  EXPECT_GT(b.target_W.x(), a.target_W.x());
  // A new plan renews it at once, before T.
  const NavTarget c = next_nav_target(r, nullptr, tr, a.t0 + 0.5 * a.T, on, a, true);
  EXPECT_DOUBLE_EQ(c.t0, a.t0 + 0.5 * a.T);
}

// local_target.hold_plan_clock: a held target whose T is longer than its time on the plan (here
// the robot stands 1.5 m behind the plan's clock, so the speed bound stretches T) holds the
// plan's clock back at its renewal: the next target follows on from where this one lay on the
// plan, not from where the clock ran to; without it the next target lies T - t_plan further on.
TEST(TargetRule, AHeldTargetThatOutranItsPlanTimeHoldsThePlansClockBack) {
  TargetRuleParams r = rule();
  r.local.renew_at_T = true;
  r.local.body_limits = false;
  Trajectory tr = straight({0, 0}, {20, 0}, 0.5);
  const Eigen::Vector3d behind(-1.5, 0, 0);  // the plan's clock 0 is at x = 0
  const NavTarget a = next_nav_target(r, nullptr, tr, 0.0, behind, NavTarget{}, true);
  ASSERT_TRUE(a.valid);
  EXPECT_DOUBLE_EQ(a.plan_time, r.local.look_ahead);
  ASSERT_GT(a.T, r.local.look_ahead + 0.5) << "the speed bound should stretch T past its plan time";
  const Eigen::Vector3d on(a.target_W.x(), a.target_W.y(), 0.0);
  const NavTarget b = next_nav_target(r, nullptr, tr, a.t0 + a.T, on, a, false);
  ASSERT_TRUE(b.valid);
  EXPECT_NEAR(b.clock_slip, a.T - r.local.look_ahead, 1e-9);
  EXPECT_NEAR(b.plan_time, 2.0 * r.local.look_ahead, 1e-9);
  EXPECT_TRUE(b.target_W.isApprox(tr.position(2.0 * r.local.look_ahead)));
  // The caller adds the slip to the trajectory's delay: its clock then reads b's start.
  tr.delay += b.clock_slip;
  EXPECT_NEAR(tr.clock(a.t0 + a.T), r.local.look_ahead, 1e-9);
  r.local.hold_plan_clock = false;
  const NavTarget c = next_nav_target(r, nullptr, straight({0, 0}, {20, 0}, 0.5), a.t0 + a.T, on, a, false);
  EXPECT_DOUBLE_EQ(c.clock_slip, 0.0);
  EXPECT_NEAR(c.plan_time, a.T + r.local.look_ahead, 1e-9);
}

// local_target.retime_deviation: a held target the robot is pushed away from (farther than the
// law's own solution r0 exp(-c Phi) by more than the threshold) is set again from where the robot
// is, with a T that fits the new distance; a robot on the law's solution keeps its target.
TEST(TargetRule, AHeldTargetIsRetimedWhenThePushLeavesTheLawsSolution) {
  TargetRuleParams r = rule();
  r.local.renew_at_T = true;
  r.local.retime_deviation = 0.35;
  const Trajectory tr = straight({0, 0}, {20, 0}, 0.5);
  const NavTarget a = next_nav_target(r, nullptr, tr, 0.0, Eigen::Vector3d(0, 0, 0), NavTarget{}, true);
  ASSERT_TRUE(a.valid);
  ASSERT_NEAR(a.r0, 1.0, 1e-9);
  const double tau = 0.5 * a.T;
  const double r_nom = a.r0 * std::exp(-pt_rate_constant(r.k_r, r.m, a.T) * pt_phi_increment(r.m, a.T, 0.0, tau));
  // On the law's solution, and 0.3 m behind it: kept.
  EXPECT_EQ(next_nav_target(r, nullptr, tr, tau, Eigen::Vector3d(a.target_W.x() - r_nom, 0, 0), a, false), a);
  EXPECT_EQ(next_nav_target(r, nullptr, tr, tau, Eigen::Vector3d(a.target_W.x() - r_nom - 0.3, 0, 0), a, false), a);
  // Pushed 0.5 m sideways off it: the same point from here, a new window.
  const Eigen::Vector3d pushed(a.target_W.x() - r_nom, 0.5, 0);
  const NavTarget b = next_nav_target(r, nullptr, tr, tau, pushed, a, false);
  EXPECT_TRUE(b.retimed);
  EXPECT_TRUE(b.target_W.isApprox(a.target_W));
  EXPECT_DOUBLE_EQ(b.t0, tau);
  EXPECT_NEAR(b.r0, (a.target_W - pushed.head<2>()).norm(), 1e-12);
  EXPECT_GE(b.T, r.local.min_time);
  EXPECT_DOUBLE_EQ(b.plan_time, a.plan_time);
  // Off (0) or with targets renewed at arrival: kept.
  r.local.retime_deviation = 0.0;
  EXPECT_EQ(next_nav_target(r, nullptr, tr, tau, pushed, a, false), a);
}

TEST(TargetRule, TheGoalIsHeldOnceItIsTheTarget) {
  const TargetRuleParams r = rule();
  const Trajectory tr = straight({0, 0}, {2, 0}, 0.5);  // 4 s
  const NavTarget g = next_nav_target(r, nullptr, tr, 3.0, Eigen::Vector3d(1.5, 0, 0), NavTarget{}, true);
  ASSERT_TRUE(g.final);
  EXPECT_TRUE(g.target_W.isApprox(Eigen::Vector2d(2, 0)));
  // Past its T the goal stays the target (the law's extension (9)).
  EXPECT_EQ(next_nav_target(r, nullptr, tr, g.t0 + g.T + 5.0, Eigen::Vector3d(1.9, 0, 0), g, false), g);
}

TEST(TargetRule, InfeasibleLookAheadGivesNoTarget) {
  TargetRuleParams r = rule();
  r.k_r = 2.0;  // k_r·r0 >= v_max for any r0 >= 0.5 m
  const Trajectory tr = straight({0, 0}, {10, 0}, 0.5);
  EXPECT_FALSE(next_nav_target(r, nullptr, tr, 0.0, Eigen::Vector3d(0, -2, 0), NavTarget{}, true).valid);
}

// Free only within |y| <= 0.2.
class Corridor final : public PlanningMap {
 public:
  Eigen::Vector2d min_corner() const override { return {-1, -5}; }
  Eigen::Vector2d max_corner() const override { return {20, 5}; }
  double resolution() const override { return 0.1; }
  bool in_collision(const Eigen::Vector2d& p) const override { return std::abs(p.y()) > 0.2; }
  double clearance(const Eigen::Vector2d& p) const override { return 0.2 - std::abs(p.y()); }
  bool nearest_obstacle(const Eigen::Vector2d&, double, ObstaclePair*) const override { return false; }
  double terrain_cost(const Eigen::Vector2d&, Eigen::Vector2d*) const override { return 0.0; }
  double obstacle_density(const Eigen::Vector2d&, double) const override { return 0.0; }
};

TEST(TargetRule, NarrowTerrainRetargetsEveryPeriodWithTheCorridorHeading) {
  TargetRuleParams r = rule();
  r.narrow.periodic_retarget = true;  // the rule before issue 14, still available
  r.narrow.heading_hold = true;       // with the heading hold (an addition, the default before issue 17)
  const Trajectory tr = straight({0, 0}, {10, 0}, 0.5);
  const ElevationMap unknown(Eigen::Vector2d(-1, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const std::vector<CorridorSample> c = annotate_corridor(r.narrow, Corridor{}, unknown, tr, 4.0, Eigen::Vector2d(2, 0));
  const NavTarget a = next_nav_target(r, &c, tr, 4.0, Eigen::Vector3d(2, 0, 0.3), NavTarget{}, false);
  ASSERT_TRUE(a.valid);
  ASSERT_TRUE(a.has_heading);
  EXPECT_NEAR(a.heading, 0.0, 0.02);
  EXPECT_NEAR((a.target_W - Eigen::Vector2d(2, 0)).norm(), r.narrow.hold_look_ahead, 0.06);
  // Within the retarget period: kept; after it: renewed from the robot's new position.
  EXPECT_EQ(next_nav_target(r, &c, tr, 4.1, Eigen::Vector3d(2.05, 0, 0), a, false), a);
  const NavTarget b = next_nav_target(r, &c, tr, 4.0 + r.narrow.retarget_period_s, Eigen::Vector3d(2.1, 0, 0), a, false);
  EXPECT_DOUBLE_EQ(b.t0, 4.0 + r.narrow.retarget_period_s);
  EXPECT_GT(b.target_W.x(), a.target_W.x());
}

// Issue 14/17: by default a narrow-terrain target is kept past the retarget period until it is
// reached (or its T passes, or a new plan comes), so the law runs each target to its T; a
// look-ahead target is replaced by the centre-line target as soon as the terrain turns narrow.
TEST(TargetRule, NarrowTerrainRenewsAtArrivalOnly) {
  TargetRuleParams r = rule();
  ASSERT_FALSE(r.narrow.periodic_retarget);
  r.narrow.steer_gain = 0.0;  // the centre-line target itself (planner.literal), not steered
  const Trajectory tr = straight({0, 0}, {10, 0}, 0.5);
  const ElevationMap unknown(Eigen::Vector2d(-1, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const std::vector<CorridorSample> c = annotate_corridor(r.narrow, Corridor{}, unknown, tr, 4.0, Eigen::Vector2d(2, 0));
  NavTarget look_ahead;
  look_ahead.valid = true;
  look_ahead.target_W = Eigen::Vector2d(3.0, 0.0);
  look_ahead.t0 = 3.9;
  look_ahead.T = 4.0;
  const NavTarget a = next_nav_target(r, &c, tr, 4.0, Eigen::Vector3d(2, 0, 0), look_ahead, false);
  ASSERT_TRUE(a.valid);
  EXPECT_TRUE(a.narrow);
  EXPECT_DOUBLE_EQ(a.t0, 4.0);
  EXPECT_EQ(next_nav_target(r, &c, tr, 4.0 + 2 * r.narrow.retarget_period_s, Eigen::Vector3d(2.1, 0, 0), a, false), a);
  const NavTarget b = next_nav_target(r, &c, tr, 4.6, Eigen::Vector3d(a.target_W.x() - 0.03, 0, 0), a, false);
  EXPECT_DOUBLE_EQ(b.t0, 4.6);
  EXPECT_GT(b.target_W.x(), a.target_W.x());
}

// Issue 17: by default (the law unmodified, the target steered towards the centre line) the
// target moves with the robot: it is renewed every retarget period, from the robot's position,
// and carries no heading for the controller.
TEST(TargetRule, SteeredNarrowTargetIsRenewedEveryPeriodWithoutAHeading) {
  TargetRuleParams r = rule();
  r.narrow.heading_hold = false;  // the option with the law unmodified (the default holds the heading)
  ASSERT_TRUE(narrow_steers(r.narrow));
  ASSERT_FALSE(r.narrow.heading_hold);
  const Trajectory tr = straight({0, 0}, {10, 0}, 0.5);
  const ElevationMap unknown(Eigen::Vector2d(-1, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const std::vector<CorridorSample> c = annotate_corridor(r.narrow, Corridor{}, unknown, tr, 4.0, Eigen::Vector2d(2, 0));
  const NavTarget a = next_nav_target(r, &c, tr, 4.0, Eigen::Vector3d(2, 0, 0), NavTarget{}, false);
  ASSERT_TRUE(a.valid);
  EXPECT_TRUE(a.narrow);
  EXPECT_FALSE(a.has_heading);
  EXPECT_NEAR((a.target_W - Eigen::Vector2d(2, 0)).norm(), r.narrow.look_ahead, 1e-6);
  EXPECT_EQ(next_nav_target(r, &c, tr, 4.1, Eigen::Vector3d(2.02, 0, 0), a, false), a);
  const NavTarget b =
      next_nav_target(r, &c, tr, 4.0 + r.narrow.retarget_period_s, Eigen::Vector3d(2.05, 0.03, 0), a, false);
  EXPECT_DOUBLE_EQ(b.t0, 4.0 + r.narrow.retarget_period_s);
  EXPECT_NEAR((b.target_W - Eigen::Vector2d(2.05, 0.03)).norm(), r.narrow.look_ahead, 1e-6);  // from the robot
  EXPECT_LT(b.target_W.y(), 0.03);  // turned towards the centre line y = 0
}

// Open floor for x < x0, then a corridor |y| <= 0.2 up to x = 14.
class EntryCorridor final : public PlanningMap {
 public:
  explicit EntryCorridor(double x0) : x0_(x0) {}
  Eigen::Vector2d min_corner() const override { return {-1, -5}; }
  Eigen::Vector2d max_corner() const override { return {20, 5}; }
  double resolution() const override { return 0.1; }
  bool in_collision(const Eigen::Vector2d& p) const override { return p.x() >= x0_ && p.x() <= 14.0 && std::abs(p.y()) > 0.2; }
  double clearance(const Eigen::Vector2d&) const override { return 1.0; }
  bool nearest_obstacle(const Eigen::Vector2d&, double, ObstaclePair*) const override { return false; }
  double terrain_cost(const Eigen::Vector2d&, Eigen::Vector2d*) const override { return 0.0; }
  double obstacle_density(const Eigen::Vector2d&, double) const override { return 0.0; }

 private:
  double x0_;
};

// The rule with the law unmodified (the line-up on).
TargetRuleParams line_up_rule() {
  TargetRuleParams r = rule();
  r.narrow.heading_hold = false;
  return r;
}

// The corridor record of `tr` for a robot at `robot` at time t, on EntryCorridor(x0) with a plank
// 0.35 m wide from x0 to 14 (a line-up only before a narrow surface).
std::vector<CorridorSample> plank_record(const TargetRuleParams& r, const Trajectory& tr, double x0,
                                         const Eigen::Vector2d& robot, double t) {
  const ElevationMap plank = testing::plank_elevation(Eigen::Vector2d(-1, -5), Eigen::Vector2d(20, 5), x0, 14.0, 0.175);
  return annotate_corridor(r.narrow, EntryCorridor(x0), plank, tr, t, robot);
}

// Issue 17, the line-up (law unmodified): its target is aimed (core/navigation/line_up_aim.hpp)
// and held to arrival, through new plans that line up with the same entry; it gives way at the
// entry (the corridor rule), on arrival, and to a plan that lines up with another entry.
TEST(TargetRule, ALineUpTargetIsHeldThroughNewPlansUntilArrival) {
  const TargetRuleParams r = line_up_rule();
  const Trajectory tr = straight({1, 0}, {13, 0}, 0.5);
  auto corridor = [&](double x0, const Eigen::Vector2d& robot, double t) { return plank_record(r, tr, x0, robot, t); };
  const Eigen::Vector3d robot(3.0, 0.6, 0.4);  // 0.6 m off the line, 3 m before the entry at x = 6, turned
  const std::vector<CorridorSample> c = corridor(6.0, robot.head<2>(), 4.0);
  const NavTarget a = next_nav_target(r, &c, tr, 4.0, robot, NavTarget{}, false);
  ASSERT_TRUE(a.valid);
  ASSERT_TRUE(a.line_up);
  EXPECT_NEAR(a.entry_W.x(), 6.0, 0.06);
  EXPECT_NEAR(a.target_W.y(), 0.0, 0.02);  // on the centre line's extension, between staging point and entry
  EXPECT_GE(a.target_W.x(), a.stage_W.x() - 1e-9);
  EXPECT_LE(a.target_W.x(), a.entry_W.x() + 1e-9);
  // The aimed point is the best of the candidates: no worse than the rule's staging point itself.
  const PtTimeBound bound{r.law_limits.v_max, r.k_r, r.m, r.local.min_time};
  const LineUpAim aimed = aim_line_up(r.law, Pose2{robot.x(), robot.y(), robot.z()}, a.stage_W, a.entry_W, 0.0,
                                      kLineUpAimStep, [&](double r0) {
                                        return narrow_prescribed_time(bound, r0, bound.min_time, r.narrow.line_up_speed);
                                      });
  EXPECT_NEAR((aimed.target - a.target_W).norm(), 0.0, 1e-9);
  EXPECT_GE(a.T, aimed.T - 1e-9);  // the aimed T (body limits may lengthen it, never shorten it)
  // Held through a new plan with the same entry, while the robot walks towards it.
  const Eigen::Vector3d later(3.3, 0.45, 0.3);
  const std::vector<CorridorSample> c2 = corridor(6.0, later.head<2>(), 5.0);
  EXPECT_EQ(next_nav_target(r, &c2, tr, 5.0, later, a, true), a);
  // Arrived: a new line-up target (the robot on the line now: the entry), set now.
  const Eigen::Vector3d there(a.target_W.x() - 0.02, a.target_W.y(), 0.0);
  const NavTarget b = next_nav_target(r, &c2, tr, 9.0, there, a, false);
  EXPECT_DOUBLE_EQ(b.t0, 9.0);
  EXPECT_TRUE(b.line_up);
  // At the entry: the corridor rule.
  const Eigen::Vector3d at_entry(5.9, 0.0, 0.0);
  EXPECT_FALSE(next_nav_target(r, &c2, tr, 12.0, at_entry, b, false).line_up);
  // A new plan that lines up with another entry (the corridor now starts at x = 7): replaced.
  const std::vector<CorridorSample> c3 = corridor(7.0, later.head<2>(), 5.0);
  const NavTarget d = next_nav_target(r, &c3, tr, 5.0, later, a, true);
  EXPECT_TRUE(d.line_up);
  EXPECT_NEAR(d.entry_W.x(), 7.0, 0.06);
  EXPECT_DOUBLE_EQ(d.t0, 5.0);
}

// A robot that comes to the staging point from beside and ahead of it, turned (as down to the
// bridge's ramp from its +y side): the aimed line-up would reach the entry more than
// kLineUpViaAbove off the axis, so the rule sends it to one of the record's via points first; the
// via is held through a plan whose record shows no narrow terrain near the robot; once reached the
// rule goes on to the staging point, and no second via is chosen for that entry, even for a robot
// turned away again.
TEST(TargetRule, ARobotComingFromTheSideGoesThroughOneViaPoint) {
  const TargetRuleParams r = line_up_rule();
  const Trajectory tr = straight({1, 0}, {13, 0}, 0.5);
  auto corridor = [&](double x0, const Eigen::Vector2d& robot, double t) { return plank_record(r, tr, x0, robot, t); };
  const Eigen::Vector3d robot(5.67, 2.59, -0.58);  // 2.6 m beside the entry at x = 6, 0.3 m before it, turned
  const std::vector<CorridorSample> c = corridor(6.0, robot.head<2>(), 6.0);
  const CorridorSample* entry = nullptr;
  for (const CorridorSample& s : c)
    if (s.entry) entry = &s;
  ASSERT_NE(entry, nullptr);
  ASSERT_FALSE(entry->vias.empty());
  const NavTarget a = next_nav_target(r, &c, tr, 6.0, robot, NavTarget{}, false);
  ASSERT_TRUE(a.line_up);
  ASSERT_TRUE(a.via) << "target (" << a.target_W.transpose() << ")";
  bool listed = false;
  for (const Eigen::Vector2d& v : entry->vias) listed = listed || (v - a.target_W).norm() < 1e-9;
  EXPECT_TRUE(listed);
  EXPECT_GT(a.target_W.y(), 0.0) << "the via lies on the robot's side";
  EXPECT_LT(a.target_W.x(), a.stage_W.x()) << "and behind the staging point";
  // Held through a plan whose record has no narrow terrain near the robot (the plank far ahead).
  const Eigen::Vector3d on_the_way(4.5, 2.2, -1.5);
  const std::vector<CorridorSample> far = corridor(12.5, on_the_way.head<2>(), 7.0);
  EXPECT_EQ(next_nav_target(r, &far, tr, 7.0, on_the_way, a, true), a);
  // Reached: on to the staging point (aimed), no via, the memory kept.
  const Eigen::Vector3d at_via(a.target_W.x(), a.target_W.y() - 0.02, -2.5);
  const std::vector<CorridorSample> c2 = corridor(6.0, at_via.head<2>(), 8.0);
  const NavTarget b = next_nav_target(r, &c2, tr, 8.0, at_via, a, false);
  ASSERT_TRUE(b.line_up);
  EXPECT_FALSE(b.via);
  EXPECT_TRUE(b.via_used);
  // Back at the first pose (b reached there, so the rule chooses anew): no second via for this
  // entry; the same target without the memory gets one.
  NavTarget reached_here = b;
  reached_here.target_W = robot.head<2>();
  reached_here.t0 = 8.5;
  const NavTarget d = next_nav_target(r, &c, tr, 9.0, robot, reached_here, false);
  ASSERT_TRUE(d.line_up);
  EXPECT_FALSE(d.via);
  EXPECT_TRUE(d.via_used);
  reached_here.via_used = false;
  EXPECT_TRUE(next_nav_target(r, &c, tr, 9.0, robot, reached_here, false).via);
}

}  // namespace
}  // namespace ptnav
