// Tests core/navigation/run_metrics.hpp: sample statistics and the local-target arrival tracker.
#include "core/navigation/run_metrics.hpp"

#include <gtest/gtest.h>

namespace ptnav {
namespace {

TEST(SampleStats, MeanMaxStddev) {
  SampleStats s;
  EXPECT_EQ(s.mean(), 0.0);
  for (double x : {1.0, 2.0, 3.0, 4.0}) s.add(x);
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean(), 2.5);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_NEAR(s.stddev(), std::sqrt(1.25), 1e-12);
}

TEST(ArrivalTracker, LateArrivalGivesPositiveError) {
  ArrivalTracker a;
  a.arrival_tolerance = 0.1;
  a.set_target({1.0, 0.0}, 2.0, 1.0);  // set at t = 2, planned to arrive at t = 3
  // the robot moves along x at 0.5 m/s from x = 0 at t = 2: r <= 0.1 at x >= 0.9, t = 3.8
  for (int k = 0; k <= 400; ++k) {
    const double t = 2.0 + 0.005 * k;
    a.update({0.5 * (t - 2.0), 0.0}, t);
  }
  EXPECT_EQ(a.arrived, 1);
  EXPECT_NEAR(a.error.mean(), 0.8, 0.006);
  ASSERT_EQ(a.r_at_T.count, 1);
  EXPECT_NEAR(a.r_at_T.max, 0.5, 0.003);
  EXPECT_FALSE(a.active);
}

TEST(ArrivalTracker, EarlyArrivalStillRecordsRAtT) {
  ArrivalTracker a;
  a.arrival_tolerance = 0.1;
  a.set_target({1.0, 0.0}, 0.0, 4.0);
  for (int k = 0; k <= 1000; ++k) a.update({std::min(1.0, 0.5 * 0.005 * k), 0.0}, 0.005 * k);  // there at t = 2
  EXPECT_EQ(a.arrived, 1);
  EXPECT_NEAR(a.error.mean(), 1.8 - 4.0, 0.006);
  ASSERT_EQ(a.r_at_T.count, 1);
  EXPECT_NEAR(a.r_at_T.max, 0.0, 1e-12);
  a.set_target({2.0, 0.0}, 5.0, 1.0);  // replacing an arrived target is not "superseded"
  EXPECT_EQ(a.superseded, 0);
}

TEST(ArrivalTracker, SupersededTargetIsNotASample) {
  ArrivalTracker a;
  a.set_target({5.0, 0.0}, 0.0, 4.0);
  a.update({0.0, 0.0}, 1.0);
  a.set_target({6.0, 0.0}, 1.0, 4.0);
  a.set_target({6.0, 0.0}, 1.0, 4.0);  // the same again: ignored
  EXPECT_EQ(a.superseded, 1);
  EXPECT_EQ(a.arrived, 0);
  EXPECT_EQ(a.error.count, 0);
}

// The fraction reached by T and r(T) over every target (issue 14): a target reached early counts
// as reached by T with its arrival distance; one still short at T counts with r(T); a superseded
// one in neither.
TEST(ArrivalTracker, ReachedByTAndRAtTOverAllTargets) {
  ArrivalTracker a;
  a.arrival_tolerance = 0.05;
  a.set_target({1.0, 0.0}, 0.0, 4.0);
  int k = 0;
  for (; 0.005 * k < 3.0; ++k) a.update({std::min(1.0, 0.5 * 0.005 * k), 0.0}, 0.005 * k);  // within 5 cm at 1.9 s
  EXPECT_EQ(a.reached_by_T, 1);
  ASSERT_EQ(a.r_at_T_all.count, 1);
  EXPECT_LE(a.r_at_T_all.max, 0.05);
  a.set_target({2.0, 0.0}, 3.0, 1.0);  // walks at 0.5 m/s: 0.5 m short at T
  for (; 0.005 * k < 4.5; ++k) a.update({1.0 + 0.5 * (0.005 * k - 3.0), 0.0}, 0.005 * k);
  EXPECT_EQ(a.reached_by_T, 1);
  ASSERT_EQ(a.r_at_T_all.count, 2);
  EXPECT_NEAR(a.r_at_T_all.max, 0.5, 0.003);
  a.set_target({3.0, 0.0}, 4.5, 1.0);
  a.set_target({4.0, 0.0}, 4.6, 1.0);  // the previous one superseded: no sample
  EXPECT_EQ(a.targets, 4);
  EXPECT_EQ(a.superseded, 2);
  EXPECT_EQ(a.r_at_T_all.count, 2);
}

}  // namespace
}  // namespace ptnav
