// Tests core/planning/obvp.hpp: the closed-form OBVP cost against an independent numeric optimum
// (minimum-norm piecewise-constant acceleration), and T* against a dense scan + golden section.
#include "core/planning/obvp.hpp"

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace ptnav {
namespace {

// min Σ‖a_k‖² h over N piecewise-constant accelerations meeting p(T) = p1, v(T) = v1 (per axis).
double numeric_energy(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                      const Eigen::Vector2d& v1, double T, int N) {
  const double h = T / N;
  Eigen::MatrixXd C(2, N);
  for (int k = 0; k < N; ++k) {
    C(0, k) = h;                                 // effect of a_k on v(T)
    C(1, k) = h * (T - (k + 1) * h) + 0.5 * h * h;  // effect of a_k on p(T)
  }
  double energy = 0.0;
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector2d b(v1(axis) - v0(axis), p1(axis) - p0(axis) - v0(axis) * T);
    const Eigen::VectorXd a = C.transpose() * (C * C.transpose()).ldlt().solve(b);
    energy += a.squaredNorm() * h;
  }
  return energy;
}

TEST(Obvp, QuarticRootsAreRoots) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const double p = u(rng), q = u(rng), r = u(rng);
    double roots[4];
    const int n = solve_depressed_quartic(p, q, r, roots);
    for (int i = 0; i < n; ++i) {
      const double x = roots[i];
      EXPECT_NEAR(((x * x + p) * x + q) * x + r, 0.0, 1e-8 * std::max(1.0, x * x * x * x)) << p << " " << q << " " << r;
    }
  }
  // x⁴ − 5x² + 4 = (x²−1)(x²−4): four roots ±1, ±2.
  double roots[4];
  ASSERT_EQ(solve_depressed_quartic(-5.0, 0.0, 4.0, roots), 4);
}

TEST(Obvp, EnergyMatchesIndependentNumericOptimum) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-10.0, 10.0), vel(-1.0, 1.0), dur(0.5, 20.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector2d p0(pos(rng), pos(rng)), p1(pos(rng), pos(rng)), v0(vel(rng), vel(rng)), v1(vel(rng), vel(rng));
    const double T = dur(rng);
    const double closed = obvp_energy(p0, v0, p1, v1, T);
    const double numeric = numeric_energy(p0, v0, p1, v1, T, 4000);
    EXPECT_NEAR(closed, numeric, 1e-5 * std::max(1.0, closed)) << "trial " << trial;
    // The cubic piece meets the boundary conditions and has that energy.
    const PolyPiece piece = obvp_piece(p0, v0, p1, v1, T);
    Trajectory traj;
    traj.pieces.push_back(piece);
    EXPECT_LT((traj.position(T) - p1).norm(), 1e-9);
    EXPECT_LT((traj.velocity(T) - v1).norm(), 1e-9);
    double e = 0.0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) e += traj.acceleration((k + 0.5) * T / n).squaredNorm() * T / n;
    EXPECT_NEAR(e, closed, 1e-6 * std::max(1.0, closed));
  }
}

TEST(Obvp, OptimalTimeIsTheMinimiser) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> pos(-10.0, 10.0), vel(-1.0, 1.0), wt(0.5, 50.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d p0(pos(rng), pos(rng)), p1(pos(rng), pos(rng)), v0(vel(rng), vel(rng));
    const Eigen::Vector2d v1 = (trial % 2 == 0) ? Eigen::Vector2d::Zero() : Eigen::Vector2d(vel(rng), vel(rng));
    const double w_t = wt(rng), w_e = 1.0;
    const ObvpSolution s = obvp_optimal(p0, v0, p1, v1, w_t, w_e);
    ASSERT_GT(s.T, 0.0);
    EXPECT_NEAR(s.cost, obvp_cost(p0, v0, p1, v1, s.T, w_t, w_e), 1e-12 * s.cost);
    // Dense scan: no T on a fine log grid does better.
    auto g = [&](double T) { return obvp_cost(p0, v0, p1, v1, T, w_t, w_e); };
    double best_T = 0.0, best = 1e300;
    for (double T = 1e-2; T < 1e3; T *= 1.001) {
      if (g(T) < best) {
        best = g(T);
        best_T = T;
      }
    }
    EXPECT_LE(s.cost, best * (1 + 1e-9)) << "trial " << trial;
    // Golden section around the scan's best agrees with T* to 1e-6 relative.
    double a = best_T / 1.002, b = best_T * 1.002;
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 200; ++it) {
      const double c = b - phi * (b - a), d = a + phi * (b - a);
      if (g(c) < g(d)) b = d;
      else a = c;
    }
    EXPECT_NEAR(0.5 * (a + b), s.T, 1e-6 * s.T) << "trial " << trial;
    // The numeric optimum at T* equals the closed-form cost there.
    EXPECT_NEAR(w_t * s.T + w_e * numeric_energy(p0, v0, p1, v1, s.T, 4000), s.cost, 1e-5 * s.cost);
  }
}

TEST(Obvp, LowerBoundOnTimeIsRespected) {
  const Eigen::Vector2d p0(0, 0), p1(10, 0), z(0, 0);
  const ObvpSolution free = obvp_optimal(p0, z, p1, z, 10.0, 1.0);
  const ObvpSolution bounded = obvp_optimal(p0, z, p1, z, 10.0, 1.0, free.T * 2.0);
  EXPECT_NEAR(bounded.T, free.T * 2.0, 1e-12);
  EXPECT_GT(bounded.cost, free.cost);
}

}  // namespace
}  // namespace ptnav
