// Tests core/control/ptc_study.hpp: the paper's Fig. 4 on the nonlinear model (3) at 500 Hz.
// (a) each of the eight starts is at the target at T = 4 s: r(T) < 1e-3 m, |delta(T)| < 1e-3 rad;
// (b, c) with the disturbance at t = 2 s the PT law has r < 0.01 m at T, the CLF baseline has not
// converged by T; metrics are consistent with the time series.
#include "core/control/ptc_study.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;

const PtcStudyResult& study() {
  static const PtcStudyResult s = run_ptc_study(ReactiveParams{}, Fig4aControllers::kBoth);
  return s;
}

TEST(PtcStudy, UsesThePapersGainsWithoutLimitsAndASmallRStop) {
  const ReactiveParams& p = study().params;
  EXPECT_EQ(p.pt.prescribed_time_s, 4.0);
  EXPECT_EQ(p.pt.k_r, 0.01);
  EXPECT_EQ(p.pt.m, 1);
  EXPECT_EQ(p.alpha, 1.0);
  EXPECT_EQ(p.control_rate_hz, 500.0);
  EXPECT_FALSE(p.limits.enabled);
  EXPECT_LE(p.r_stop, 1e-4);
}

TEST(PtcStudy, Fig4aStartsAreOnTheCircleWithDistinctInitialBearings) {
  const std::vector<Pose2> starts = fig4a_starts();
  ASSERT_EQ(starts.size(), 8u);
  std::vector<double> abs_delta;
  for (const Pose2& s : starts) {
    const PolarState ps = polar_state(s, {0, 0});
    EXPECT_NEAR(ps.r, 2.0, 1e-12);
    abs_delta.push_back(std::abs(ps.delta));
  }
  std::sort(abs_delta.begin(), abs_delta.end());
  for (std::size_t i = 1; i < abs_delta.size(); ++i) EXPECT_GT(abs_delta[i] - abs_delta[i - 1], 0.1);
  EXPECT_NEAR(abs_delta.back(), 0.9 * kPi, 1e-12);
}

TEST(PtcStudy, Fig4aEveryStartArrivesAtT) {
  int ptc_runs = 0;
  for (const StudyRun& run : study().fig4a) {
    if (run.controller != ReactiveController::kPtc) continue;
    ++ptc_runs;
    EXPECT_LT(run.metrics.r_at_T, 1e-3) << run.name;
    EXPECT_LT(std::abs(run.metrics.delta_at_T), 1e-3) << run.name;
    ASSERT_TRUE(run.metrics.t_conv.has_value()) << run.name;
    EXPECT_LE(*run.metrics.t_conv, 4.0) << run.name;
    // Peak |v_r| of (7): (k_r + (1+m)/T) r0 = 1.02 m/s (Proposition 2), up to 1 % on (3).
    double peak_vr = 0.0;
    for (const ClosedLoopSample& s : run.result.samples) peak_vr = std::max(peak_vr, std::abs(s.out.rates.v_r));
    EXPECT_LE(peak_vr, 1.02 * 1.01) << run.name;
    EXPECT_GT(peak_vr, 1.0) << run.name;
  }
  EXPECT_EQ(ptc_runs, 8);
}

TEST(PtcStudy, Fig4aClfFromTheSameStartsIsNotThereAtT) {
  for (const StudyRun& run : study().fig4a) {
    if (run.controller != ReactiveController::kClf) continue;
    EXPECT_GT(run.metrics.r_at_T, 0.05) << run.name;  // closed form: ~0.2 m at 4 s from 2 m
  }
}

TEST(PtcStudy, Fig4bcPtMeetsTAfterTheDisturbanceAndClfDoesNot) {
  const StudyRun& pt = study().fig4bc_ptc;
  const StudyRun& clf = study().fig4bc_clf;
  EXPECT_NEAR(pt.setup.start.x, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(pt.setup.start.y, -std::sqrt(2.0), 1e-15);
  ASSERT_EQ(pt.setup.disturbances.size(), 1u);
  EXPECT_EQ(pt.setup.disturbances[0].time_s, 2.0);
  EXPECT_EQ(pt.setup, clf.setup);
  // The disturbance really moved both robots away from the target at t = 2.
  const std::size_t k2 = 1000;
  for (const StudyRun* run : {&pt, &clf}) {
    EXPECT_GT(run->result.samples[k2].out.polar.r, run->result.samples[k2 - 1].out.polar.r + 0.2) << run->name;
  }
  EXPECT_LT(pt.metrics.r_at_T, 0.01);
  EXPECT_LT(std::abs(pt.metrics.delta_at_T), 0.01);
  ASSERT_TRUE(pt.metrics.t_conv.has_value());
  EXPECT_LE(*pt.metrics.t_conv, 4.0);
  EXPECT_GT(clf.metrics.r_at_T, 0.01);
  ASSERT_TRUE(clf.metrics.t_conv.has_value());  // it does converge, later
  EXPECT_GT(*clf.metrics.t_conv, 4.0);
  // Phases: PT after the disturbance, stopped at the target (inside r_stop = 1e-5 m) by T; the
  // CLF never uses the PT law.
  EXPECT_EQ(pt.result.samples[1500].out.phase, ReactivePhase::kPt);
  EXPECT_EQ(pt.result.samples[2000].out.phase, ReactivePhase::kStopped);
  EXPECT_EQ(clf.result.samples[10].out.phase, ReactivePhase::kClf);
}

TEST(PtcStudy, MetricsMatchTheTimeSeries) {
  const StudyRun& run = study().fig4bc_clf;
  const auto& s = run.result.samples;
  ASSERT_EQ(s.size(), 7501u);  // 15 s at 500 Hz, both ends
  EXPECT_EQ(run.metrics.r_at_T, s[2000].out.polar.r);
  double peak = 0.0, integral = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    peak = std::max(peak, std::abs(s[k].out.twist.v_y));
    if (k + 1 < s.size()) integral += s[k].out.twist.v_y * s[k].out.twist.v_y * run.result.h;
  }
  EXPECT_EQ(run.metrics.peak_vy, peak);
  EXPECT_NEAR(run.metrics.int_vy2, integral, 1e-12);
  // t_conv: the tolerance holds from there on and fails just before.
  const auto k_conv = static_cast<std::size_t>(std::llround(*run.metrics.t_conv / run.result.h));
  EXPECT_FALSE(s[k_conv - 1].out.polar.r < 0.01 && std::abs(s[k_conv - 1].out.polar.delta) < 0.01);
  for (std::size_t k = k_conv; k < s.size(); ++k) {
    ASSERT_TRUE(s[k].out.polar.r < 0.01 && std::abs(s[k].out.polar.delta) < 0.01) << k;
  }
}

TEST(PtcStudy, TConvIsEmptyWhenTheRunEndsUnconverged) {
  ClosedLoopResult r;
  r.h = 0.5;
  ClosedLoopSample a;
  a.out.polar = {1.0, 0.0};
  r.samples = {a, a};
  EXPECT_FALSE(compute_metrics(r, 0.5).t_conv.has_value());
  r.samples[1].out.polar = {0.001, 0.001};
  r.samples[1].t = 0.5;
  EXPECT_EQ(compute_metrics(r, 0.5).t_conv, 0.5);
}

}  // namespace
}  // namespace ptnav
