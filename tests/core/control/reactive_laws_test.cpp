// Tests core/control/reactive_laws.hpp: the PT law (7) and its integrated-gain step on the
// linearised plant (4) (convergence by T and the input bound of Proposition 2 over >= 1000 seeded
// cases), the naive zero-order hold as the negative control, the CLF law (9), edge inputs.
#include "core/control/reactive_laws.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;

PtLawParams paper_gains(int m = 1) { return {4.0, 0.01, 0.01, m}; }

// Phi(tau) = (T/m)((T/(T - tau))^m - 1).
double phi(double T, int m, double tau) { return T / m * (std::pow(T / (T - tau), m) - 1.0); }

TEST(PtLaw, MatchesEq7) {
  const PtLawParams p = paper_gains();
  const PolarRates v = pt_law(p, 4.0, {2.0, 0.5}, 2.0);
  // c = 0.01 + 2/4 = 0.51, mu(2) = (4/2)^2 = 4.
  EXPECT_NEAR(v.v_r, -0.51 * 4 * 2.0, 1e-12);
  EXPECT_NEAR(v.v_delta, -0.51 * 4 * 0.5, 1e-12);
  // At t = 0 the peak: (k_r + (1+m)/T) r0 = 1.02 m/s for r0 = 2 (core/DESIGN.md D3).
  EXPECT_NEAR(pt_law(p, 4.0, {2.0, 0.0}, 0.0).v_r, -1.02, 1e-12);
}

TEST(PtLaw, StepFractionIsTheExactSolutionOf4) {
  // One step from the exact state reproduces the closed form r0 exp(-c Phi).
  const int m = 2;
  const double T = 3.0, c = pt_rate_constant(0.01, m, T), h = 0.002;
  for (double tau : {0.0, 0.5, 1.7, 2.9, 2.996}) {
    const double f = pt_step_fraction(c, m, T, tau, h);
    const double expected = 1.0 - std::exp(-c * (phi(T, m, tau + h) - phi(T, m, tau)));
    EXPECT_NEAR(f, expected, 1e-12 * std::max(1.0, expected)) << tau;
  }
  EXPECT_EQ(pt_step_fraction(c, m, T, T - h, h), 1.0);  // the step that reaches T
  EXPECT_EQ(pt_step_fraction(c, m, T, T + 5, h), 1.0);
  EXPECT_EQ(pt_step_fraction(c, m, T, std::nextafter(T, 0.0), h), 1.0);
}

// Runs the integrated-gain step on (4) from x0; returns x at T and the peak |v|.
struct LinearRun {
  double r_T;
  double delta_T;
  double peak_vr;
  double peak_vd;
};
LinearRun run_linear(const PtLawParams& p, double T, PolarState s, double h) {
  LinearRun out{0, 0, 0, 0};
  const auto n = static_cast<long>(std::ceil(T / h - 1e-9));
  for (long k = 0; k < n; ++k) {
    const PolarRates v = pt_law_step(p, T, s, k * h, h);
    out.peak_vr = std::max(out.peak_vr, std::abs(v.v_r));
    out.peak_vd = std::max(out.peak_vd, std::abs(v.v_delta));
    s.r += h * v.v_r;
    s.delta += h * v.v_delta;
  }
  out.r_T = s.r;
  out.delta_T = s.delta;
  return out;
}

// Property (issue 2): >= 1000 seeded cases r0 in [0.1, 10] m, delta0 in [-pi, pi), T in [0.5, 10] s,
// m in {1, 2, 3}: on (4) at 500 Hz the state is 0 at T (to rounding), and the inputs stay within the
// bound of Proposition 2, |v_r| <= (k_r + (1+m)/T) r0 and |v_delta| <= (k_delta + (1+m)/T)|delta0|
// (the step is the average of (7) over the step, and |v| of (7) decreases from its t = 0 value).
TEST(PtLaw, PropertyConvergesByTWithBoundedInputsOnTheLinearisedPlant) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> r0(0.1, 10), d0(-kPi, kPi), Td(0.5, 10), kd(0.0, 1.0);
  const double h = 1.0 / 500.0;
  for (int i = 0; i < 1200; ++i) {
    const PtLawParams p{4.0, i % 3 ? 0.01 : kd(rng), i % 3 ? 0.01 : kd(rng), 1 + i % 3};
    const PolarState s0{r0(rng), d0(rng)};
    // T on the control grid, as the navigator sets targets at ticks.
    const double T = std::round(Td(rng) / h) * h;
    const LinearRun run = run_linear(p, T, s0, h);
    ASSERT_LT(std::abs(run.r_T), 1e-12 * s0.r) << i;
    ASSERT_LT(std::abs(run.delta_T), 1e-12 * std::max(1.0, std::abs(s0.delta))) << i;
    const double bound_r = pt_rate_constant(p.k_r, p.m, T) * s0.r;
    const double bound_d = pt_rate_constant(p.k_delta, p.m, T) * std::abs(s0.delta);
    ASSERT_LE(run.peak_vr, bound_r * (1 + 1e-12)) << i;
    ASSERT_LE(run.peak_vd, bound_d * (1 + 1e-12) + 1e-300) << i;
  }
}

// Negative control: the naive zero-order hold of (7) at 100 Hz overshoots near T.
TEST(PtLaw, NaiveZeroOrderHoldOvershootsNearT) {
  const PtLawParams p = paper_gains();
  const double T = 4.0;
  for (double rate : {50.0, 100.0, 300.0}) {
    const double h = 1.0 / rate;
    PolarState naive{2.0, 1.0};
    PolarState exact = naive;
    bool crossed = false;
    double worst = 0.0;
    const auto n = static_cast<long>(std::llround(T / h));
    for (long k = 0; k < n; ++k) {
      const PolarRates vn = pt_law(p, T, naive, k * h);
      naive.r += h * vn.v_r;
      naive.delta += h * vn.v_delta;
      if (naive.r < 0) crossed = true;  // passed through the target
      worst = std::max(worst, std::abs(naive.r));
      const PolarRates ve = pt_law_step(p, T, exact, k * h, h);
      exact.r += h * ve.v_r;
      exact.delta += h * ve.v_delta;
      ASSERT_GE(exact.r, -1e-15);  // the integrated gain never passes the target
    }
    EXPECT_TRUE(crossed) << rate;
    EXPECT_GT(std::abs(naive.r), 1e-3) << rate << ": naive r(T) = " << naive.r;
    EXPECT_LT(std::abs(exact.r), 1e-12) << rate;
  }
}

TEST(ClfLaw, MatchesEq9AndStepNeverPassesTheTarget) {
  const ClfLawParams p;
  const PolarRates v = clf_law(p, {2.0, 0.5});
  EXPECT_NEAR(v.v_r, -2.0 / 3.0, 1e-15);
  EXPECT_NEAR(v.v_delta, -0.5 / 3.0, 1e-15);
  // Default gains are <= 1 1/s: the step is (9) itself.
  const PolarRates vs = clf_law_step(p, {2.0, 0.5}, 0.002);
  EXPECT_EQ(vs.v_r, v.v_r);
  // A stiff gain is capped at 1/h.
  const ClfLawParams stiff{1.0, 1.0, 100.0, 1e-3};
  const PolarRates vc = clf_law_step(stiff, {1e-4, 0.3}, 0.002);
  EXPECT_NEAR(vc.v_delta * 0.002, -0.3, 1e-15);
}

TEST(Laws, FiniteForEveryFiniteInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double big = std::numeric_limits<double>::max();
  const PtLawParams p = paper_gains(3);
  const double T = 4.0;
  const double taus[] = {-1.0, 0.0, 2.0, std::nextafter(T, 0.0), T - 1e-300, T, T + 1, 1e300, -1e300};
  const PolarState states[] = {{0, 0}, {0, kPi}, {0, -kPi}, {1e-300, 1e-300}, {big, kPi}, {2, -kPi}};
  for (double tau : taus) {
    for (const PolarState& s : states) {
      for (const PolarRates& v : {pt_law(p, T, s, tau), pt_law_step(p, T, s, tau, 0.002), clf_law(ClfLawParams{}, s),
                                  clf_law_step(ClfLawParams{}, s, 0.002)}) {
        ASSERT_TRUE(std::isfinite(v.v_r) && std::isfinite(v.v_delta)) << tau << " " << s.r << " " << s.delta;
      }
    }
  }
  // Huge m: mu = (T/(T - tau))^(1+m) overflows without the log-domain cap.
  const PtLawParams huge_m{4.0, 0.01, 0.01, 1000};
  EXPECT_TRUE(std::isfinite(pt_law(huge_m, T, {1, 1}, 3.9).v_r));
  EXPECT_TRUE(std::isfinite(pt_law_step(huge_m, T, {1, 1}, 3.9, 0.002).v_r));
  // Degenerate step length or T: finite, never NaN.
  EXPECT_TRUE(std::isfinite(pt_law_step(p, T, {1, 1}, 0.0, 0.0).v_r));
  EXPECT_TRUE(std::isfinite(pt_law_step(p, T, {1, 1}, 0.0, nan).v_r));
  EXPECT_TRUE(std::isfinite(pt_law_step(p, 0.0, {1, 1}, 0.0, 0.002).v_r));
  EXPECT_TRUE(std::isfinite(pt_law(p, nan, {1, 1}, 0.0).v_r));
}

}  // namespace
}  // namespace ptnav
