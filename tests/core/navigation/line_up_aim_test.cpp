// Tests core/navigation/line_up_aim.hpp: the arrival heading of the PT law held on one target on
// the ideal body, the staging distance 2.33 sqrt(alpha) that makes it the line of sight (the
// derivation in core/navigation/narrow_terrain.hpp), and the aimed line-up target.
#include "core/navigation/line_up_aim.hpp"

#include <vector>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/navigation/narrow_terrain.hpp"

namespace ptnav {
namespace {

// T as the line-up rule times it: the PT law (m = 1) starting at 0.5 m/s.
double line_up_time(double r0) { return 2.0 * r0 / 0.5; }

double arrival(const ReactiveParams& law, double heading, double r0) {
  bool arrived = false;
  const double psi = predicted_arrival_heading(law, Pose2{0, 0, heading}, {r0, 0}, line_up_time(r0), 50.0, &arrived);
  EXPECT_TRUE(arrived) << "heading " << heading << ", r0 " << r0;
  return psi;
}

// From 2.33 sqrt(alpha) on the line of sight the robot arrives heading along it, whatever its
// heading error at the start (small errors; seeded random), for the paper's alpha = 1 and for
// alpha = 0.25 at half the distance. From 1.2 m about half the error is left (0.46 to first order).
TEST(LineUpAim, FromTheStagingDistanceTheLawArrivesAlongTheLineOfSight) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> err(-0.5, 0.5);
  ReactiveParams law;  // the paper's gains, alpha = 1 m^2
  ReactiveParams quarter = law;
  quarter.alpha = 0.25;
  for (int i = 0; i < 20; ++i) {
    const double e = err(rng);
    EXPECT_LT(std::abs(arrival(law, e, 2.33)), 0.02 + 0.05 * std::abs(e)) << "e = " << e;
    EXPECT_LT(std::abs(arrival(quarter, e, 2.33 * 0.5)), 0.02 + 0.05 * std::abs(e)) << "e = " << e;
    if (std::abs(e) > 0.1) {
      const double left = arrival(law, e, 1.2) / e;
      EXPECT_GT(left, 0.3) << "e = " << e;
      EXPECT_LT(left, 0.6) << "e = " << e;
    }
  }
}

// The aimed target is the candidate whose two legs (to it, then on to the entry) arrive at the
// entry heading closest to the axis: checked against every candidate by hand, for robots off the
// line and turned away; an aligned robot on the line gets the entry itself.
TEST(LineUpAim, AimsAtThePointFromWhichTheEntryIsReachedAlongTheAxis) {
  const ReactiveParams law;
  const Eigen::Vector2d stage(0, 0), entry(2.33, 0);
  const double step = 0.2;
  // On the line, heading along it: the entry (no second leg needed, nothing better).
  LineUpAim a = aim_line_up(law, Pose2{-0.5, 0.0, 0.0}, stage, entry, 0.0, step, line_up_time);
  ASSERT_GE(a.heading_error, 0.0);
  EXPECT_NEAR((a.target - entry).norm(), 0.0, 1e-9);
  EXPECT_LT(a.heading_error, 0.01);
  EXPECT_NEAR(a.T, line_up_time(2.83), 1e-9);
  // Off the line and turned away (the last two so far that even the best leaves 0.35-0.8 rad: the
  // rule's limit, which a robot that close must walk off).
  for (const Pose2 robot : {Pose2{-1.0, 1.5, -0.5}, Pose2{1.0, -1.2, 1.2}, Pose2{-0.3, 0.6, 1.5}}) {
    a = aim_line_up(law, robot, stage, entry, 0.0, step, line_up_time);
    ASSERT_GE(a.heading_error, 0.0);
    double best = 1e9;
    for (int i = 0; i <= 12; ++i) {
      const Eigen::Vector2d q = entry + (stage - entry) * (std::min(2.33, i * step) / 2.33);
      Pose2 at_q, at_entry;
      ASSERT_TRUE(predicted_arrival(law, robot, q, line_up_time, &at_q, nullptr));
      if (i == 0) at_entry = at_q;
      else ASSERT_TRUE(predicted_arrival(law, at_q, entry, line_up_time, &at_entry, nullptr));
      best = std::min(best, std::abs(wrap_angle(at_entry.yaw)));
    }
    EXPECT_NEAR(a.heading_error, best, 1e-9) << robot.x << ", " << robot.y << ", " << robot.yaw;
    if (robot.x < -0.5) {
      EXPECT_LT(a.heading_error, 0.15);
    }
    // Aiming at the entry directly arrives no closer to the axis (from the first pose: 3 times further off).
    Pose2 direct;
    ASSERT_TRUE(predicted_arrival(law, robot, entry, line_up_time, &direct, nullptr));
    EXPECT_LE((robot.x < -0.5 ? 3.0 : 1.0) * a.heading_error, std::abs(wrap_angle(direct.yaw)) + 1e-9)
        << robot.x << ", " << robot.y << ", " << robot.yaw;
  }
  // No feasible T for any candidate: nothing aimed (the caller keeps the rule's target).
  a = aim_line_up(law, Pose2{-1.0, 1.0, 0.0}, stage, entry, 0.0, step, [](double) { return -1.0; });
  EXPECT_LT(a.heading_error, 0.0);
}

// A robot that comes to the staging point from beside and ahead of it (the bridge's ramp from its
// +y side, 2026-12-25: at (-3.66, 2.63) turned -0.58 rad, the staging point 2.0 m west and 2.5 m
// south of it) reaches the entry more than 1 rad off the axis however the target is aimed on the
// segment; through the best via point beside and behind the staging point the law arrives within
// 0.2 rad, and the chosen via is the best of the candidates by its score (checked by hand).
TEST(LineUpAim, AViaPointTurnsARobotComingFromTheSide) {
  const ReactiveParams law;
  const Eigen::Vector2d stage(-5.66, 0.12), entry(-3.33, 0.04);
  const double axis = std::atan2(entry.y() - stage.y(), entry.x() - stage.x());
  const Pose2 robot{-3.66, 2.63, -0.58};
  const LineUpAim direct = aim_line_up(law, robot, stage, entry, axis, 0.2, line_up_time);
  ASSERT_GE(direct.heading_error, 0.0);
  EXPECT_GT(direct.heading_error, 1.0);
  const Eigen::Vector2d d = (entry - stage).normalized(), n(-d.y(), d.x());
  std::vector<Eigen::Vector2d> vias;
  for (const double back : kLineUpViaBack)
    for (const double side : kLineUpViaSide) vias.push_back(stage - back * d + side * n);
  const LineUpVia v = aim_line_up_via(law, robot, vias, stage, entry, axis, kLineUpViaPerMetre, line_up_time);
  ASSERT_GE(v.heading_error, 0.0);
  EXPECT_LT(v.heading_error, 0.2);
  EXPECT_LT(v.score, direct.heading_error);
  EXPECT_GT(n.dot(v.target - stage), 0.0) << "the via lies on the robot's side of the axis";
  for (const Eigen::Vector2d& q : vias) {
    Pose2 a, b, c;
    if (!predicted_arrival(law, robot, q, line_up_time, &a, nullptr) ||
        !predicted_arrival(law, a, stage, line_up_time, &b, nullptr) ||
        !predicted_arrival(law, b, entry, line_up_time, &c, nullptr))
      continue;
    const Eigen::Vector2d p(robot.x, robot.y);
    const double score = std::abs(wrap_angle(c.yaw - axis)) +
                         kLineUpViaPerMetre * ((q - p).norm() + (stage - q).norm() - (stage - p).norm());
    EXPECT_GE(score, v.score - 1e-9) << q.transpose();
  }
  // No candidate: nothing chosen.
  EXPECT_LT(aim_line_up_via(law, robot, {}, stage, entry, axis, kLineUpViaPerMetre, line_up_time).heading_error, 0.0);
}

}  // namespace
}  // namespace ptnav
