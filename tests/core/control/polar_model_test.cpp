// Tests core/control/polar_model.hpp: the model (3) in ptnav's CCW sign convention (finite
// differences on a simulated pose), the allocation (6) against (5) and an independent numeric
// minimisation, the printed (6b) as a negative control, and the exact twist integration.
#include "core/control/polar_model.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace ptnav {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(WrapAngle, MapsToHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), -kPi);  // [-pi, pi): +pi maps to -pi
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), -kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * kPi, 1e-15);
  EXPECT_NEAR(wrap_angle(1e6), std::remainder(1e6, 2 * kPi), 1e-9);
  EXPECT_EQ(wrap_angle(std::numeric_limits<double>::quiet_NaN()), 0.0);
  EXPECT_EQ(wrap_angle(std::numeric_limits<double>::infinity()), 0.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> a(-1e4, 1e4);
  for (int i = 0; i < 10000; ++i) {
    const double w = wrap_angle(a(rng));
    ASSERT_GE(w, -kPi);
    ASSERT_LT(w, kPi);
  }
}

TEST(PolarState, DistanceAndBearingInCcwConvention) {
  // Robot at the origin facing +x, target to the left (+y): delta = +pi/2 (CCW from heading).
  PolarState s = polar_state({0, 0, 0}, {0, 2});
  EXPECT_DOUBLE_EQ(s.r, 2.0);
  EXPECT_NEAR(s.delta, kPi / 2, 1e-15);
  // Facing +y, the same target is straight ahead.
  s = polar_state({0, 0, kPi / 2}, {0, 2});
  EXPECT_NEAR(s.delta, 0.0, 1e-15);
  // Target behind: delta = -pi (the wrap's closed end).
  s = polar_state({1, 0, 0}, {0, 0});
  EXPECT_DOUBLE_EQ(s.delta, -kPi);
  // At the target delta is 0, not NaN.
  s = polar_state({3, 4, 1.0}, {3, 4});
  EXPECT_EQ(s.r, 0.0);
  EXPECT_EQ(s.delta, 0.0);
  // Coordinates whose difference overflows stay finite.
  s = polar_state({-1e308, -1e308, 0}, {1e308, 1e308});
  EXPECT_TRUE(std::isfinite(s.r));
  EXPECT_TRUE(std::isfinite(s.delta));
}

// Finite differences of (r, delta) along a simulated pose under a constant body twist.
TEST(PolarModel, SignOfOmegaMatchesFiniteDifferencesOnASimulatedPose) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pos(-5, 5), ang(-kPi, kPi), vel(-2, 2);
  int paper_sign_wrong = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose2 pose{pos(rng), pos(rng), ang(rng)};
    const Eigen::Vector2d target(pos(rng), pos(rng));
    const BodyTwist u{vel(rng), vel(rng), vel(rng)};
    const PolarState s = polar_state(pose, target);
    if (s.r < 0.5 || std::abs(std::abs(s.delta) - kPi) < 0.1) continue;  // keep clear of the wrap
    const double eps = 1e-5;
    const PolarState sp = polar_state(integrate_twist(pose, u, eps), target);
    const PolarState sm = polar_state(integrate_twist(pose, u, -eps), target);
    const double r_dot = (sp.r - sm.r) / (2 * eps);
    const double delta_dot = wrap_angle(sp.delta - sm.delta) / (2 * eps);
    const PolarRates model = polar_rates(s, u);
    EXPECT_NEAR(model.v_r, r_dot, 1e-6);
    EXPECT_NEAR(model.v_delta, delta_dot, 1e-6);
    // The paper's "+omega" (clockwise-positive omega) is off by 2 omega here.
    const double paper_delta_dot = model.v_delta + 2 * u.omega;
    if (std::abs(u.omega) > 0.1 && std::abs(paper_delta_dot - delta_dot) > 0.1) ++paper_sign_wrong;
  }
  EXPECT_GT(paper_sign_wrong, 100);
}

TEST(IntegrateTwist, MatchesFineRk4OfTheWorldFrameKinematics) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> vel(-3, 3), ang(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const Pose2 p0{0.5, -0.2, ang(rng)};
    const BodyTwist u{vel(rng), vel(rng), i % 10 == 0 ? 0.0 : vel(rng)};
    const double h = 0.3;
    // RK4 of x' = R(yaw)[vx; vy], yaw' = omega.
    auto f = [&](const Eigen::Vector3d& q) {
      return Eigen::Vector3d(std::cos(q.z()) * u.v_x - std::sin(q.z()) * u.v_y,
                             std::sin(q.z()) * u.v_x + std::cos(q.z()) * u.v_y, u.omega);
    };
    Eigen::Vector3d q(p0.x, p0.y, p0.yaw);
    const int n = 2000;
    const double dt = h / n;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3d k1 = f(q), k2 = f(q + dt / 2 * k1), k3 = f(q + dt / 2 * k2), k4 = f(q + dt * k3);
      q += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    const Pose2 p1 = integrate_twist(p0, u, h);
    EXPECT_NEAR(p1.x, q.x(), 1e-10);
    EXPECT_NEAR(p1.y, q.y(), 1e-10);
    EXPECT_NEAR(wrap_angle(p1.yaw - q.z()), 0.0, 1e-10);
  }
}

// The paper's (6) as printed: (6b) lacks the factor r on the v_delta term (core/DESIGN.md D1).
// (6a) is taken in ptnav's CCW sign, so only (6b) differs from allocate_twist.
BodyTwist allocate_as_printed(double alpha, const PolarState& s, const PolarRates& in) {
  const double c = std::cos(s.delta), sn = std::sin(s.delta), r = s.r;
  const double D = r * r * c * c + alpha;
  const double b = in.v_r * sn + r * in.v_delta * c;
  return {(-in.v_r * c * (r * r + alpha) + alpha * in.v_delta * sn) / D, -alpha * b / D, -r * c * b / D};
}

// (5) via polar_rates, defined for r > 0.
PolarRates recover(const PolarState& s, const BodyTwist& u) { return polar_rates(s, u); }

TEST(Allocation, ReproducesTheInputsThroughEq5AndThePrintedFormulaDoesNot) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> r0(0.05, 10), ang(-kPi, kPi), vr(-5, 5), vd(-5, 5), al(0.1, 10);
  double worst = 0.0, printed_worst = 0.0;
  int printed_bad = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double alpha = i < n / 2 ? 1.0 : al(rng);
    const PolarState s{r0(rng), ang(rng)};
    const PolarRates in{vr(rng), vd(rng)};
    const PolarRates back = recover(s, allocate_twist(alpha, s, in));
    const double scale = 1.0 + std::abs(in.v_r) + std::abs(in.v_delta);
    worst = std::max({worst, std::abs(back.v_r - in.v_r) / scale, std::abs(back.v_delta - in.v_delta) / scale});
    const PolarRates bad = recover(s, allocate_as_printed(alpha, s, in));
    const double err = std::max(std::abs(bad.v_r - in.v_r), std::abs(bad.v_delta - in.v_delta));
    printed_worst = std::max(printed_worst, err);
    if (err > 1e-3) ++printed_bad;
  }
  EXPECT_LT(worst, 1e-9);
  // The printed (6b) fails (5) in most cases (all but r ~ 1 or sin(delta) v_delta ~ 0).
  EXPECT_GT(printed_bad, n / 2) << "printed (6b) worst miss " << printed_worst;
  EXPECT_GT(printed_worst, 0.1);
}

// Independent minimisation of v_y^2 + alpha omega^2 over the solutions of (5): the solution set is
// a line u_p + t n (u_p by a least-squares solve, n the null space of the 2x3 map); minimise
// along it by golden-section search.
BodyTwist numeric_minimiser(double alpha, const PolarState& s, const PolarRates& in) {
  const double c = std::cos(s.delta), sn = std::sin(s.delta), r = s.r;
  Eigen::Matrix<double, 2, 3> M;
  M << -c, -sn, 0.0, sn / r, -c / r, -1.0;
  const Eigen::Vector3d up = M.completeOrthogonalDecomposition().solve(Eigen::Vector2d(in.v_r, in.v_delta));
  const Eigen::Vector3d nv = Eigen::Vector3d(M.row(0).transpose()).cross(Eigen::Vector3d(M.row(1).transpose())).normalized();
  auto cost = [&](double t) {
    const Eigen::Vector3d u = up + t * nv;
    return u.y() * u.y() + alpha * u.z() * u.z();
  };
  double lo = -1e3 * (1 + up.norm()), hi = -lo;
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  for (int it = 0; it < 300; ++it) {
    if (cost(a) < cost(b)) hi = b; else lo = a;
    a = hi - g * (hi - lo);
    b = lo + g * (hi - lo);
  }
  const Eigen::Vector3d u = up + 0.5 * (lo + hi) * nv;
  return {u.x(), u.y(), u.z()};
}

TEST(Allocation, IsTheMinimiserOfLateralAndTurningEffort) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> r0(0.1, 10), ang(-kPi, kPi), v(-3, 3), al(0.1, 10);
  for (int i = 0; i < 1000; ++i) {
    const double alpha = i % 2 ? 1.0 : al(rng);
    const PolarState s{r0(rng), ang(rng)};
    const PolarRates in{v(rng), v(rng)};
    const BodyTwist ua = allocate_twist(alpha, s, in);
    const BodyTwist un = numeric_minimiser(alpha, s, in);
    const double ja = ua.v_y * ua.v_y + alpha * ua.omega * ua.omega;
    const double jn = un.v_y * un.v_y + alpha * un.omega * un.omega;
    const double scale = 1.0 + std::abs(un.v_x) + std::abs(un.v_y) + std::abs(un.omega);
    ASSERT_LE(ja, jn + 1e-9 * scale * scale) << i;
    ASSERT_NEAR(ua.v_x, un.v_x, 1e-6 * scale) << i;
    ASSERT_NEAR(ua.v_y, un.v_y, 1e-6 * scale) << i;
    ASSERT_NEAR(ua.omega, un.omega, 1e-6 * scale) << i;
  }
}

TEST(Allocation, FiniteForEdgeInputs) {
  const double big = 1e150;
  const PolarState states[] = {{0.0, 0.0}, {0.0, kPi / 2}, {0.0, -kPi}, {1e-300, 1.0}, {1.0, kPi / 2},
                               {1.0, -kPi}, {1e6, 0.3}, {1.0, kPi + 0.1}};
  const PolarRates inputs[] = {{0, 0}, {1, 1}, {-big, big}, {1e-300, -1e-300}};
  for (const PolarState& s : states) {
    for (const PolarRates& in : inputs) {
      const BodyTwist u = allocate_twist(1.0, s, in);
      EXPECT_TRUE(std::isfinite(u.v_x) && std::isfinite(u.v_y) && std::isfinite(u.omega))
          << s.r << " " << s.delta << " " << in.v_r;
    }
  }
  // At cos(delta) = 0 the optimum turns nothing and walks the bearing sideways.
  const BodyTwist u = allocate_twist(1.0, {2.0, kPi / 2}, {-1.0, 0.5});
  EXPECT_NEAR(u.omega, 0.0, 1e-15);
  EXPECT_NEAR(u.v_y, 1.0, 1e-15);
  EXPECT_NEAR(u.v_x, 1.0, 1e-15);
}

}  // namespace
}  // namespace ptnav
