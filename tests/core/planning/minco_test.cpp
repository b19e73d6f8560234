// Tests core/planning/minco.hpp: band LU, the MINCO s = 3 solve against an independent dense
// KKT solve, junction continuity, closed-form energy, adjoint gradients against finite
// differences, the time map, and degenerate inputs.
#include "core/planning/minco.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace ptnav {
namespace {

// %g text of a number for RecordProperty.
std::string fmt_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

using Pva = Eigen::Matrix<double, 2, 3>;

struct Problem {
  Pva head;
  Pva tail;
  Eigen::Matrix2Xd q;
  Eigen::VectorXd t;
};

// A random problem with n pieces: waypoints about 1 m apart, durations in [0.3, 1.5] s.
Problem random_problem(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), dur(0.3, 1.5);
  Problem p;
  p.head.col(0) << u(*rng), u(*rng);
  p.head.col(1) << u(*rng), u(*rng);
  p.head.col(2) << u(*rng), u(*rng);
  p.q.resize(2, n - 1);
  Eigen::Vector2d at = p.head.col(0);
  for (int i = 0; i < n - 1; ++i) {
    at += Eigen::Vector2d(1.0 + 0.3 * u(*rng), 0.5 * u(*rng));
    p.q.col(i) = at;
  }
  p.tail.col(0) = at + Eigen::Vector2d(1.0, 0.2);
  p.tail.col(1) << u(*rng), u(*rng);
  p.tail.col(2) << u(*rng), u(*rng);
  p.t.resize(n);
  for (int i = 0; i < n; ++i) p.t(i) = dur(*rng);
  return p;
}

// Value of derivative `order` of the monomial basis s^k at s, k = 0..5.
Eigen::Matrix<double, 6, 1> basis(double s, int order) {
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = order; k < 6; ++k) {
    double f = 1.0;
    for (int j = 0; j < order; ++j) f *= k - j;
    b(k) = f * std::pow(s, k - order);
  }
  return b;
}

// The same minimum-jerk problem solved densely: minimise sum_i int ||jerk||^2 subject to the
// head/tail p, v, a, the waypoints and p, v, a continuity (jerk and snap continuity are NOT
// imposed; they must come out of optimality). KKT system with the Hessian from Gauss–Legendre
// quadrature, solved by full-pivot LU. Returns 6N x 2 coefficients and the energy.
Eigen::MatrixX2d dense_min_jerk(const Problem& p, double* energy) {
  const int n = static_cast<int>(p.t.size());
  const int nv = 6 * n;
  const int nc = 6 + 4 * (n - 1);
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(nv, nv);
  const double gl_x[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gl_w[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  for (int i = 0; i < n; ++i) {
    for (int g = 0; g < 3; ++g) {
      const double s = 0.5 * p.t(i) * (gl_x[g] + 1.0);
      const Eigen::Matrix<double, 6, 1> b3 = basis(s, 3);
      h.block<6, 6>(6 * i, 6 * i) += 0.5 * p.t(i) * gl_w[g] * b3 * b3.transpose();
    }
  }
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(nc, nv);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(nc, 2);
  int row = 0;
  for (int k = 0; k < 3; ++k, ++row) {
    c.block<1, 6>(row, 0) = basis(0.0, k).transpose();
    d.row(row) = p.head.col(k).transpose();
  }
  for (int i = 0; i + 1 < n; ++i) {
    c.block<1, 6>(row, 6 * i) = basis(p.t(i), 0).transpose();
    d.row(row++) = p.q.col(i).transpose();
    for (int k = 0; k < 3; ++k, ++row) {
      c.block<1, 6>(row, 6 * i) = basis(p.t(i), k).transpose();
      c.block<1, 6>(row, 6 * i + 6) = -basis(0.0, k).transpose();
    }
  }
  for (int k = 0; k < 3; ++k, ++row) {
    c.block<1, 6>(row, 6 * (n - 1)) = basis(p.t(n - 1), k).transpose();
    d.row(row) = p.tail.col(k).transpose();
  }
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(nv + nc, nv + nc);
  kkt.topLeftCorner(nv, nv) = 2.0 * h;
  kkt.topRightCorner(nv, nc) = c.transpose();
  kkt.bottomLeftCorner(nc, nv) = c;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nv + nc, 2);
  rhs.bottomRows(nc) = d;
  const Eigen::MatrixXd sol = kkt.fullPivLu().solve(rhs);
  Eigen::MatrixX2d coeffs = sol.topRows(nv);
  *energy = (coeffs.transpose() * h * coeffs).trace();
  return coeffs;
}

TEST(BandMatrix, SolvesAndTransposedSolvesMatchDense) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 40, lo = 6, up = 6;
  BandMatrix band;
  band.resize(n, lo, up);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - lo); j <= std::min(n - 1, i + up); ++j) {
      const double v = (i == j) ? 20.0 + u(rng) : u(rng);
      band(i, j) = v;
      dense(i, j) = v;
    }
  }
  const Eigen::MatrixX2d b = Eigen::MatrixX2d::Random(n, 2);
  band.factorize_lu();
  Eigen::MatrixX2d x = b, xt = b;
  band.solve(&x);
  band.solve_transposed(&xt);
  EXPECT_LT((dense * x - b).norm(), 1e-12);
  EXPECT_LT((dense.transpose() * xt - b).norm(), 1e-12);
}

TEST(MincoS3, MatchesIndependentDenseMinimumJerkSolve) {
  std::mt19937 rng(11);
  for (int n : {1, 2, 3, 5, 8, 12}) {
    const Problem p = random_problem(n, &rng);
    MincoS3 minco(p.head, p.tail, n);
    minco.set_parameters(p.q, p.t);
    double dense_energy = 0.0;
    const Eigen::MatrixX2d dense = dense_min_jerk(p, &dense_energy);
    const double scale = std::max(1.0, dense.lpNorm<Eigen::Infinity>());
    EXPECT_LT((minco.coeffs() - dense).lpNorm<Eigen::Infinity>() / scale, 1e-9) << "N = " << n;
    EXPECT_NEAR(minco.energy(), dense_energy, 1e-9 * std::max(1.0, dense_energy)) << "N = " << n;
  }
}

TEST(MincoS3, ContinuousUpToSnapAtJunctionsAndMeetsBoundaryAndWaypoints) {
  std::mt19937 rng(12);
  const int n = 10;
  const Problem p = random_problem(n, &rng);
  MincoS3 minco(p.head, p.tail, n);
  minco.set_parameters(p.q, p.t);
  const Eigen::MatrixX2d& c = minco.coeffs();
  const auto deriv = [&](int piece, double s, int order) -> Eigen::Vector2d {
    return (basis(s, order).transpose() * c.block<6, 2>(6 * piece, 0)).transpose();
  };
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((deriv(0, 0.0, k) - p.head.col(k)).norm(), 1e-10);
    EXPECT_LT((deriv(n - 1, p.t(n - 1), k) - p.tail.col(k)).norm(), 1e-9);
  }
  for (int i = 0; i + 1 < n; ++i) {
    EXPECT_LT((deriv(i, p.t(i), 0) - p.q.col(i)).norm(), 1e-10);
    for (int k = 0; k <= 4; ++k) {
      const Eigen::Vector2d left = deriv(i, p.t(i), k), right = deriv(i + 1, 0.0, k);
      EXPECT_LT((left - right).norm(), 1e-9 * std::max(1.0, left.norm())) << "junction " << i << " order " << k;
    }
  }
  // The Trajectory view agrees with the coefficients.
  const Trajectory traj = minco.trajectory();
  ASSERT_EQ(traj.pieces.size(), static_cast<std::size_t>(n));
  EXPECT_NEAR(traj.duration(), p.t.sum(), 1e-12);
  EXPECT_LT((traj.position(p.t(0) + 0.5 * p.t(1)) - deriv(1, 0.5 * p.t(1), 0)).norm(), 1e-12);
}

// Energy as a function of (q, T), for finite differences.
double energy_at(const Problem& p, const Eigen::Matrix2Xd& q, const Eigen::VectorXd& t) {
  MincoS3 minco(p.head, p.tail, static_cast<int>(t.size()));
  minco.set_parameters(q, t);
  return minco.energy();
}

TEST(MincoS3, EnergyGradientsMatchFiniteDifferences) {
  std::mt19937 rng(13);
  double worst_q = 0.0, worst_t = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    for (int n : {1, 2, 4, 9}) {
      const Problem p = random_problem(n, &rng);
      MincoS3 minco(p.head, p.tail, n);
      minco.set_parameters(p.q, p.t);
      Eigen::MatrixX2d gc = Eigen::MatrixX2d::Zero(6 * n, 2);
      Eigen::VectorXd gt = Eigen::VectorXd::Zero(n);
      Eigen::Matrix2Xd gq;
      minco.add_energy_gradient(&gc, &gt);
      minco.propagate_gradient(&gc, &gt, &gq);
      // Central differences.
      Eigen::Matrix2Xd fq(2, n - 1);
      Eigen::VectorXd ft(n);
      for (int i = 0; i < n - 1; ++i) {
        for (int a = 0; a < 2; ++a) {
          const double h = 1e-6;
          Eigen::Matrix2Xd qp = p.q, qm = p.q;
          qp(a, i) += h;
          qm(a, i) -= h;
          fq(a, i) = (energy_at(p, qp, p.t) - energy_at(p, qm, p.t)) / (2 * h);
        }
      }
      for (int i = 0; i < n; ++i) {
        const double h = 1e-6 * p.t(i);
        Eigen::VectorXd tp = p.t, tm = p.t;
        tp(i) += h;
        tm(i) -= h;
        ft(i) = (energy_at(p, p.q, tp) - energy_at(p, p.q, tm)) / (2 * h);
      }
      if (n > 1) worst_q = std::max(worst_q, (fq - gq).norm() / gq.norm());
      worst_t = std::max(worst_t, (ft - gt).norm() / gt.norm());
    }
  }
  RecordProperty("worst_relative_error_q", fmt_g(worst_q));
  RecordProperty("worst_relative_error_T", fmt_g(worst_t));
  EXPECT_LT(worst_q, 1e-6);
  EXPECT_LT(worst_t, 1e-6);
}

// An arbitrary smooth cost of the coefficients and durations propagates correctly too
// (K = sum w .* c^2 + sum T^3), so propagate_gradient is not tied to the energy.
TEST(MincoS3, AdjointPropagationOfArbitraryCostMatchesFiniteDifferences) {
  std::mt19937 rng(14);
  const int n = 6;
  const Problem p = random_problem(n, &rng);
  const Eigen::MatrixX2d w = Eigen::MatrixX2d::Random(6 * n, 2);
  const auto cost = [&](const Eigen::Matrix2Xd& q, const Eigen::VectorXd& t) {
    MincoS3 m(p.head, p.tail, n);
    m.set_parameters(q, t);
    return (w.array() * m.coeffs().array().square()).sum() + t.array().cube().sum();
  };
  MincoS3 minco(p.head, p.tail, n);
  minco.set_parameters(p.q, p.t);
  Eigen::MatrixX2d gc = 2.0 * (w.array() * minco.coeffs().array()).matrix();
  Eigen::VectorXd gt = 3.0 * p.t.array().square().matrix();
  Eigen::Matrix2Xd gq;
  minco.propagate_gradient(&gc, &gt, &gq);
  Eigen::Matrix2Xd fq(2, n - 1);
  Eigen::VectorXd ft(n);
  const double h = 1e-6;
  for (int i = 0; i < n - 1; ++i) {
    for (int a = 0; a < 2; ++a) {
      Eigen::Matrix2Xd qp = p.q, qm = p.q;
      qp(a, i) += h;
      qm(a, i) -= h;
      fq(a, i) = (cost(qp, p.t) - cost(qm, p.t)) / (2 * h);
    }
  }
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd tp = p.t, tm = p.t;
    tp(i) += h;
    tm(i) -= h;
    ft(i) = (cost(p.q, tp) - cost(p.q, tm)) / (2 * h);
  }
  EXPECT_LT((fq - gq).norm() / gq.norm(), 1e-6);
  EXPECT_LT((ft - gt).norm() / gt.norm(), 1e-6);
}

TEST(MincoS3, DegenerateInputsStayFinite) {
  Pva rest = Pva::Zero();
  // A single piece from rest to rest.
  {
    Pva tail = Pva::Zero();
    tail.col(0) << 3.0, 1.0;
    MincoS3 m(rest, tail, 1);
    m.set_parameters(Eigen::Matrix2Xd(2, 0), Eigen::VectorXd::Constant(1, 2.0));
    EXPECT_TRUE(m.coeffs().allFinite());
    EXPECT_NEAR(m.trajectory().position(2.0).x(), 3.0, 1e-12);
  }
  // Coincident waypoints, zero velocities, start = goal, and very short and long pieces.
  {
    MincoS3 m(rest, rest, 4);
    Eigen::VectorXd t(4);
    t << 1e-3, 1.0, 50.0, 0.5;
    m.set_parameters(Eigen::Matrix2Xd::Zero(2, 3), t);
    EXPECT_TRUE(m.coeffs().allFinite());
    EXPECT_NEAR(m.energy(), 0.0, 1e-12);
    Eigen::MatrixX2d gc = Eigen::MatrixX2d::Zero(24, 2);
    Eigen::VectorXd gt = Eigen::VectorXd::Zero(4);
    Eigen::Matrix2Xd gq;
    m.add_energy_gradient(&gc, &gt);
    m.propagate_gradient(&gc, &gt, &gq);
    EXPECT_TRUE(gq.allFinite());
    EXPECT_TRUE(gt.allFinite());
  }
  EXPECT_THROW(MincoS3(rest, rest, 0), std::invalid_argument);
  MincoS3 m(rest, rest, 3);
  EXPECT_THROW(m.set_parameters(Eigen::Matrix2Xd::Zero(2, 1), Eigen::VectorXd::Ones(3)), std::invalid_argument);
}

TEST(TimeMap, PositiveInverseAndDerivative) {
  for (double tau = -30.0; tau <= 30.0; tau += 0.37) {
    const double t = duration_from_tau(tau);
    EXPECT_GT(t, 0.0);
    EXPECT_NEAR(tau_from_duration(t), tau, 1e-9 * std::max(1.0, std::abs(tau)));
    const double h = 1e-6;
    const double fd = (duration_from_tau(tau + h) - duration_from_tau(tau - h)) / (2 * h);
    EXPECT_NEAR(duration_from_tau_derivative(tau), fd, 1e-6 * std::max(1.0, std::abs(fd)));
  }
  // C2 at tau = 0: T = 1, T' = 1, T'' = 1 from both sides.
  EXPECT_DOUBLE_EQ(duration_from_tau(0.0), 1.0);
  EXPECT_DOUBLE_EQ(duration_from_tau_derivative(0.0), 1.0);
  const double h = 1e-4;
  const double d2_right = (duration_from_tau(2 * h) - 2 * duration_from_tau(h) + 1.0) / (h * h);
  const double d2_left = (duration_from_tau(-2 * h) - 2 * duration_from_tau(-h) + 1.0) / (h * h);
  EXPECT_NEAR(d2_right, 1.0, 1e-3);
  EXPECT_NEAR(d2_left, 1.0, 1e-3);
}

}  // namespace
}  // namespace ptnav
