// Tests core/navigation/narrow_terrain.hpp: the principal-axis line fit of noisy samples, the
// surface centre of a known plank, the corridor record of a known corridor and the narrow-terrain
// target on it (centre line, heading, T from the walking speed), and where the rule does not apply.
#include "core/navigation/narrow_terrain.hpp"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "tests/core/navigation/corridor_fixtures.hpp"

namespace ptnav {
namespace {

Trajectory straight(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double speed) {
  const Eigen::Vector2d d = to - from;
  Trajectory t;
  t.pieces.push_back(constant_acceleration_piece(from, speed * d.normalized(), Eigen::Vector2d::Zero(), d.norm() / speed));
  return t;
}

// A 20 m × 10 m map at 0.1 m without costs; the subclasses say what is in collision.
class TestMap : public PlanningMap {
 public:
  Eigen::Vector2d min_corner() const override { return {0, -5}; }
  Eigen::Vector2d max_corner() const override { return {20, 5}; }
  double resolution() const override { return 0.1; }
  double inflation_radius() const override { return 0.3; }
  double clearance(const Eigen::Vector2d&) const override { return 1.0; }
  bool nearest_obstacle(const Eigen::Vector2d&, double, ObstaclePair*) const override { return false; }
  double terrain_cost(const Eigen::Vector2d&, Eigen::Vector2d* g) const override {
    if (g) g->setZero();
    return 0.0;
  }
  double obstacle_density(const Eigen::Vector2d&, double) const override { return 0.0; }
};

// Free only inside the corridor |y − centre_y| <= half_width, for 0 <= x <= 20.
class CorridorMap final : public TestMap {
 public:
  CorridorMap(double centre_y, double half_width) : centre_y_(centre_y), half_width_(half_width) {}
  bool in_collision(const Eigen::Vector2d& p) const override {
    return p.x() < 0 || p.x() > 20 || std::abs(p.y() - centre_y_) > half_width_;
  }
  double clearance(const Eigen::Vector2d& p) const override { return half_width_ - std::abs(p.y() - centre_y_); }

 private:
  double centre_y_, half_width_;
};

// An elevation map over [0, 10] × [0, 10] whose cells with |y − 5| < half_width are a plank top at
// 0.3 m and the rest floor, known where x lies in [x0, x1].
ElevationMap plank_map(double half_width, double x0, double x1) {
  ElevationMap e(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10), MappingParams{});
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < e.nx(); ++i)
    for (int j = 0; j < e.ny(); ++j) {
      const Eigen::Vector2d c = e.center(i, j);
      if (c.x() < x0 || c.x() > x1) continue;
      pts.emplace_back(c.x(), c.y(), std::abs(c.y() - 5.0) < half_width ? 0.3 : 0.0);
    }
  (void)e.insert_point_cloud(pts);
  return e;
}

TEST(PrincipalAxis, RecoversTheDirectionOfNoisyCollinearSamples) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::uniform_real_distribution<double> along(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double angle = -M_PI + 2 * M_PI * trial / 20.0;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle)), origin(3.0, -2.0);
    const Eigen::Vector2d normal(-dir.y(), dir.x());
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k < 40; ++k) pts.push_back(origin + along(rng) * dir + noise(rng) * normal);
    Eigen::Vector2d mean, d;
    ASSERT_TRUE(principal_axis(pts, 0.05, &mean, &d));
    EXPECT_NEAR(d.norm(), 1.0, 1e-9);
    EXPECT_GT(std::abs(d.dot(dir)), std::cos(0.02)) << "angle " << angle;  // within 0.02 rad (sign free)
    EXPECT_LT(std::abs((mean - origin).dot(normal)), 0.01);                   // the mean lies on the line
  }
}

TEST(PrincipalAxis, RefusesTooFewOrTooCloselySpreadPoints) {
  Eigen::Vector2d mean(9, 9), d(9, 9);
  const std::vector<Eigen::Vector2d> four{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  EXPECT_FALSE(principal_axis(four, 0.05, &mean, &d));
  const std::vector<Eigen::Vector2d> tight{{0, 0}, {0.01, 0}, {0.02, 0}, {0.03, 0}, {0.04, 0}};  // rms 0.014 m
  EXPECT_FALSE(principal_axis(tight, 0.05, &mean, &d));
  EXPECT_EQ(mean, Eigen::Vector2d(9, 9));  // untouched
  EXPECT_TRUE(principal_axis(tight, 0.01, &mean, &d));
  EXPECT_NEAR(std::abs(d.x()), 1.0, 1e-9);
}

TEST(SurfaceCentre, FindsTheMiddleOfAKnownPlankFromAnOffCentrePoint) {
  const NarrowTerrainParams params;
  // Plank cells: centres 4.85 … 5.15, the top spans y ∈ [4.8, 5.2] in the grid.
  const ElevationMap e = plank_map(0.2, 0.0, 10.0);
  for (double y : {4.83, 4.93, 5.0, 5.12, 5.18}) {
    Eigen::Vector2d c;
    ASSERT_TRUE(surface_centre(params, e, Eigen::Vector2d(3.0, y), Eigen::Vector2d(0, 1), &c)) << y;
    EXPECT_NEAR(c.y(), 5.0, 0.015) << "from y = " << y;
    EXPECT_NEAR(c.x(), 3.0, 1e-12);
  }
}

TEST(SurfaceCentre, NoCentreOnWideSurfacesOrUnknownCells) {
  const NarrowTerrainParams params;  // width 0.6 m
  Eigen::Vector2d c;
  const ElevationMap wide = plank_map(0.45, 0.0, 10.0);  // 0.9 m top
  EXPECT_FALSE(surface_centre(params, wide, Eigen::Vector2d(3.0, 5.0), Eigen::Vector2d(0, 1), &c));
  const ElevationMap part = plank_map(0.2, 0.0, 2.0);    // known only up to x = 2
  EXPECT_FALSE(surface_centre(params, part, Eigen::Vector2d(3.0, 5.0), Eigen::Vector2d(0, 1), &c));
  EXPECT_TRUE(surface_centre(params, part, Eigen::Vector2d(1.0, 5.0), Eigen::Vector2d(0, 1), &c));
}

TEST(Corridor, RecordsTheCentreOfANarrowCorridorNearTheRobot) {
  const NarrowTerrainParams params;
  const CorridorMap map(0.08, 0.2);  // free interval 0.4 m < 0.6 m, centred 8 cm left of the path
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  Trajectory tr = straight({1, 0}, {11, 0}, 0.5);  // 20 s
  tr.start_time = 100.0;
  const std::vector<CorridorSample> c = annotate_corridor(params, map, unknown, tr, 104.0, Eigen::Vector2d(3, 0));
  ASSERT_EQ(c.size(), 401u);  // every 0.05 s, end included
  EXPECT_DOUBLE_EQ(c.back().t, 20.0);
  int narrow = 0;
  for (const CorridorSample& s : c) {
    const bool in_window = s.t >= 4.0 - kCorridorBehind - 1e-6 && s.t <= 4.0 + kCorridorAhead + 1e-6;
    if (!s.narrow) {
      EXPECT_FALSE(in_window && s.t > 3.1 && s.t < 7.9) << s.t;  // inside the window every sample is narrow
      EXPECT_EQ(s.centre, tr.position(s.t));
      continue;
    }
    ++narrow;
    EXPECT_TRUE(in_window) << s.t;
    EXPECT_NEAR(s.centre.y(), 0.08, 0.011) << s.t;  // within one 1 cm search step
    EXPECT_FALSE(s.blocked);
  }
  EXPECT_GE(narrow, 95);
  EXPECT_LE(narrow, 102);
}

TEST(Corridor, WideTerrainIsNotNarrow) {
  const NarrowTerrainParams params;
  const CorridorMap map(0.0, 2.0);
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const Trajectory tr = straight({1, 0}, {11, 0}, 0.5);
  for (const CorridorSample& s : annotate_corridor(params, map, unknown, tr, 4.0, Eigen::Vector2d(3, 0)))
    EXPECT_FALSE(s.narrow) << s.t;
}

TEST(NarrowTarget, AimsAlongTheCentreLineAtWalkingSpeed) {
  NarrowTerrainParams hold;
  hold.heading_hold = true;  // the heading hold (an addition): centre-line target hold_look_ahead on
  const PtTimeBound bound{1.0, 0.01, 1, 0.5};
  const CorridorMap map(0.08, 0.2);
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const Trajectory tr = straight({1, 0}, {11, 0}, 0.5);
  const Eigen::Vector2d robot(3.0, 0.02);
  const std::vector<CorridorSample> c = annotate_corridor(hold, map, unknown, tr, 4.0, robot);
  NavTarget t;
  ASSERT_TRUE(narrow_target(hold, bound, c, tr, 4.0, robot, &t));
  EXPECT_TRUE(t.valid);
  EXPECT_NEAR(t.target_W.y(), 0.08, 0.011);                               // on the centre line, not the path
  EXPECT_NEAR(t.target_W.x(), robot.x() + hold.hold_look_ahead, 0.06);    // hold_look_ahead on
  ASSERT_TRUE(t.has_heading);
  EXPECT_NEAR(t.heading, 0.0, 0.02);                                      // along the corridor
  const double r0 = (t.target_W - robot).norm();
  EXPECT_NEAR(t.T, 2.0 * r0 / hold.speed, 1e-9);                          // (1 + m)·r0 / speed
  EXPECT_DOUBLE_EQ(t.t0, 4.0);
  EXPECT_FALSE(t.final);
  // The law unmodified without steering (planner.literal): the centre-line point look_ahead on, no hold.
  NarrowTerrainParams literal;
  literal.heading_hold = false;
  literal.steer_gain = 0.0;
  NavTarget tl;
  ASSERT_TRUE(narrow_target(literal, bound, c, tr, 4.0, robot, &tl));
  EXPECT_FALSE(tl.has_heading);
  EXPECT_NEAR(tl.target_W.y(), 0.08, 0.011);
  EXPECT_NEAR(tl.target_W.x(), robot.x() + literal.look_ahead, 0.06);
  EXPECT_NEAR(tl.T, 2.0 * (tl.target_W - robot).norm() / literal.speed, 1e-9);
}

// A robot ahead of the sample nearest it (a plan that starts behind it, or a robot beside a plan
// that bends away: the bridge's ramp foot, 2026-12-25) gets its target ahead of itself along the
// corridor, not the point look_ahead past that sample, which it has already passed.
TEST(NarrowTarget, TheTargetStaysAheadOfARobotPastItsNearestSample) {
  NarrowTerrainParams hold;
  hold.heading_hold = true;
  const PtTimeBound bound{1.0, 0.01, 1, 0.5};
  const CorridorMap map(0.08, 0.2);
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const Trajectory tr = straight({1, 0}, {11, 0}, 0.5);
  // The clock at 4 s puts the plan at x = 3; the samples searched (within 5 s of it) end at
  // x = 5.5; the robot stands at x = 7.
  const Eigen::Vector2d robot(7.0, 0.1);
  const std::vector<CorridorSample> c = annotate_corridor(hold, map, unknown, tr, 4.0, robot);
  NavTarget t;
  ASSERT_TRUE(narrow_target(hold, bound, c, tr, 4.0, robot, &t));
  EXPECT_GT(t.target_W.x() - robot.x(), kNarrowBehindFraction * hold.hold_look_ahead);
  EXPECT_NEAR(t.target_W.x(), robot.x() + hold.hold_look_ahead, 0.06);
  EXPECT_NEAR(t.target_W.y(), 0.08, 0.011);
}

// The default (issue 17): the target look_ahead from the robot, turned from the corridor's
// direction towards its centre line by atan(steer_gain * offset), at most steer_max; no heading
// for the controller; T from the walking speed.
TEST(NarrowTarget, SteersTowardsTheCentreLineFromTheRobot) {
  NarrowTerrainParams params;
  params.heading_hold = false;  // the option with the law unmodified (the default holds the heading)
  ASSERT_TRUE(narrow_steers(params));
  const PtTimeBound bound{1.0, 0.01, 1, 0.5};
  const CorridorMap map(0.08, 0.2);
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const Trajectory tr = straight({1, 0}, {11, 0}, 0.5);
  struct Case {
    double y;         // robot's y (the centre line is y = 0.08)
    double expected;  // bearing of the target from +x [rad]
  };
  for (const Case k : {Case{0.08, 0.0}, Case{0.02, std::atan(params.steer_gain * 0.06)},
                       Case{0.13, -std::atan(params.steer_gain * 0.05)}, Case{-0.15, params.steer_max}}) {
    const Eigen::Vector2d robot(3.0, k.y);
    const std::vector<CorridorSample> c = annotate_corridor(params, map, unknown, tr, 4.0, robot);
    NavTarget t;
    ASSERT_TRUE(narrow_target(params, bound, c, tr, 4.0, robot, &t)) << k.y;
    const Eigen::Vector2d d = t.target_W - robot;
    EXPECT_NEAR(d.norm(), params.look_ahead, 1e-6) << k.y;
    EXPECT_NEAR(std::atan2(d.y(), d.x()), k.expected, 0.03) << k.y;
    EXPECT_FALSE(t.has_heading);
    EXPECT_NEAR(t.T, 2.0 * params.look_ahead / params.speed, 1e-9);
  }
}

TEST(NarrowTarget, DoesNotApplyOnWideTerrainOrWhenDisabled) {
  const PtTimeBound bound;
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const Trajectory tr = straight({1, 0}, {11, 0}, 0.5);
  NavTarget t;
  const std::vector<CorridorSample> wide =
      annotate_corridor(NarrowTerrainParams{}, CorridorMap(0.0, 2.0), unknown, tr, 4.0, Eigen::Vector2d(3, 0));
  EXPECT_FALSE(narrow_target(NarrowTerrainParams{}, bound, wide, tr, 4.0, Eigen::Vector2d(3, 0), &t));
  const std::vector<CorridorSample> narrow =
      annotate_corridor(NarrowTerrainParams{}, CorridorMap(0.0, 0.2), unknown, tr, 4.0, Eigen::Vector2d(3, 0));
  NarrowTerrainParams off;
  off.enabled = false;
  EXPECT_FALSE(narrow_target(off, bound, narrow, tr, 4.0, Eigen::Vector2d(3, 0), &t));
  EXPECT_FALSE(narrow_target(NarrowTerrainParams{}, bound, {}, tr, 4.0, Eigen::Vector2d(3, 0), &t));
  EXPECT_FALSE(t.valid);
}

TEST(NarrowTarget, StopsShortOfAPointTheMapNowBlocks) {
  const NarrowTerrainParams params;
  const ElevationMap unknown(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), MappingParams{});
  const Trajectory tr = straight({1, 0}, {11, 0}, 0.5);
  std::vector<CorridorSample> c =
      annotate_corridor(params, CorridorMap(0.0, 0.2), unknown, tr, 4.0, Eigen::Vector2d(3, 0));
  for (CorridorSample& s : c)
    if (s.t > 4.3) s.blocked = true;  // a drop just seen 0.15 m ahead
  NavTarget t;
  ASSERT_TRUE(narrow_target(params, PtTimeBound{}, c, tr, 4.0, Eigen::Vector2d(3, 0), &t));
  EXPECT_LE(t.target_W.x(), 3.16);
}

// Open floor for x < 6, then a corridor |y| <= 0.2 up to x = 12; optionally a box blocked.
class EntryMap final : public TestMap {
 public:
  explicit EntryMap(Eigen::AlignedBox2d blocked = Eigen::AlignedBox2d()) : blocked_(blocked) {}
  bool in_collision(const Eigen::Vector2d& p) const override {
    if (!blocked_.isEmpty() && blocked_.contains(p)) return true;
    return p.x() < 0 || p.x() > 20 || (p.x() >= 6.0 && p.x() <= 12.0 && std::abs(p.y()) > 0.2);
  }

 private:
  Eigen::AlignedBox2d blocked_;
};

// The line-up before narrow terrain (the law unmodified): off the extension of the corridor's
// centre line the law gets the staging point line_up before the entry; on it, the entry itself;
// at the entry, the corridor rule; with the heading hold, or where only the free interval between
// obstacles is narrow (the floor itself open), no line-up.
TEST(NarrowTarget, LinesUpOnTheCentreLineBeforeNarrowTerrain) {
  NarrowTerrainParams params;
  params.heading_hold = false;
  const PtTimeBound bound{1.0, 0.01, 1, 0.5};
  // The corridor of EntryMap (x in [6, 12]) is a plank 0.35 m wide.
  const ElevationMap plank = testing::plank_elevation(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), 6.0, 12.0, 0.175);
  const ElevationMap* elevation = &plank;
  // Diagonally from (2, 1.5) to the corridor's entry (6, 0), then along it.
  Trajectory tr = straight({2, 1.5}, {6, 0}, 0.5);
  const double t1 = tr.duration();
  tr.pieces.push_back(constant_acceleration_piece({6, 0}, {0.5, 0}, Eigen::Vector2d::Zero(), 12.0));
  auto target_at = [&](const PlanningMap& map, const NarrowTerrainParams& p, const Eigen::Vector2d& robot, NavTarget* t) {
    const double clock = robot.x() < 6.0 ? t1 * (robot.x() - 2.0) / 4.0 : t1 + (robot.x() - 6.0) / 0.5;
    const std::vector<CorridorSample> c = annotate_corridor(p, map, *elevation, tr, clock, robot);
    return narrow_target(p, bound, c, tr, clock, robot, t);
  };
  const EntryMap open;
  NavTarget t;
  // 0.5 m off the line, 1.5 m before the entry: the staging point (4.8, 0), T from line_up_speed.
  ASSERT_TRUE(target_at(open, params, {4.5, 0.5}, &t));
  EXPECT_TRUE(t.line_up);
  EXPECT_NEAR(t.target_W.x(), 6.0 - params.line_up, 0.06);
  EXPECT_NEAR(t.target_W.y(), 0.0, 0.02);
  EXPECT_NEAR(t.T, 2.0 * (t.target_W - Eigen::Vector2d(4.5, 0.5)).norm() / params.line_up_speed, 1e-9);
  EXPECT_FALSE(t.has_heading);
  // On the line (within line_up_tolerance): the entry.
  ASSERT_TRUE(target_at(open, params, {4.9, 0.05}, &t));
  EXPECT_TRUE(t.line_up);
  EXPECT_NEAR(t.target_W.x(), 6.0, 0.06);
  EXPECT_NEAR(t.target_W.y(), 0.0, 0.02);
  // At the entry: the corridor's own rule.
  ASSERT_TRUE(target_at(open, params, {5.9, 0.05}, &t));
  EXPECT_FALSE(t.line_up);
  // A staging segment blocked near its start (beside the plan): a shorter one.
  ASSERT_TRUE(target_at(EntryMap(Eigen::AlignedBox2d(Eigen::Vector2d(4.7, -0.1), Eigen::Vector2d(4.9, 0.1))), params,
                        {4.0, 0.8}, &t));
  EXPECT_TRUE(t.line_up);
  EXPECT_GT(t.target_W.x(), 4.95);
  EXPECT_NEAR(t.target_W.y(), 0.0, 0.02);
  // Off (line_up 0, or the heading hold): no line-up target.
  NarrowTerrainParams off = params;
  off.line_up = 0.0;
  EXPECT_FALSE(target_at(open, off, {4.5, 0.5}, &t) && t.line_up);
  NarrowTerrainParams hold = params;
  hold.heading_hold = true;
  EXPECT_FALSE(target_at(open, hold, {4.5, 0.5}, &t) && t.line_up);
  // A gap between obstacles on open floor (the elevation map shows no narrow surface): the plan
  // keeps the body clear at any heading, so no line-up, whereas the corridor rule still applies.
  const ElevationMap floor = testing::plank_elevation(Eigen::Vector2d(0, -5), Eigen::Vector2d(20, 5), 0.0, -1.0, 0.0);
  elevation = &floor;
  EXPECT_FALSE(target_at(open, params, {4.5, 0.5}, &t) && t.line_up);
  ASSERT_TRUE(target_at(open, params, {6.5, 0.05}, &t));
  EXPECT_FALSE(t.line_up);
}

}  // namespace
}  // namespace ptnav
