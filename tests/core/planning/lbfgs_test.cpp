// Tests core/planning/lbfgs.hpp: convergence on Rosenbrock and convex quadratics, the stop
// tests, parameter validation, non-finite starts, and lbfgs_strerror.
#include "core/planning/lbfgs.hpp"

#include <cmath>
#include <random>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace ptnav {
namespace {

// Extended Rosenbrock: sum over pairs of 100 (x_{2i+1} - x_{2i}^2)^2 + (1 - x_{2i})^2.
double rosenbrock(const Eigen::VectorXd& x, Eigen::VectorXd* g) {
  double f = 0.0;
  for (Eigen::Index i = 0; i + 1 < x.size(); i += 2) {
    const double t1 = 1.0 - x(i), t2 = 10.0 * (x(i + 1) - x(i) * x(i));
    (*g)(i + 1) = 20.0 * t2;
    (*g)(i) = -2.0 * (x(i) * (*g)(i + 1) + t1);
    f += t1 * t1 + t2 * t2;
  }
  return f;
}

TEST(Lbfgs, SolvesRosenbrockFromTheClassicStart) {
  for (int n : {2, 10, 100}) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; i += 2) {
      x(i) = -1.2;
      x(i + 1) = 1.0;
    }
    LbfgsParams p;
    p.g_epsilon = 1e-8;
    p.delta = 0.0;
    p.past = 0;
    const LbfgsResult r = lbfgs_minimize(p, rosenbrock, &x);
    EXPECT_TRUE(r.ok()) << lbfgs_strerror(r.status);
    EXPECT_LT((x - Eigen::VectorXd::Ones(n)).lpNorm<Eigen::Infinity>(), 1e-6) << "n = " << n;
    EXPECT_LT(r.f, 1e-12);
    EXPECT_LT(r.iterations, 40 * n + 100);
  }
}

TEST(Lbfgs, SolvesIllConditionedConvexQuadratics) {
  std::mt19937 rng(3);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 5; ++trial) {
    const int n = 30;
    Eigen::MatrixXd m(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) m(i, j) = nd(rng);
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(m);
    const Eigen::MatrixXd qm = qr.householderQ();
    Eigen::VectorXd eig(n);
    for (int i = 0; i < n; ++i) eig(i) = std::pow(10.0, 3.0 * i / (n - 1));  // condition 1e3
    const Eigen::MatrixXd a = qm * eig.asDiagonal() * qm.transpose();
    Eigen::VectorXd b(n);
    for (int i = 0; i < n; ++i) b(i) = nd(rng);
    const Eigen::VectorXd x_star = a.ldlt().solve(b);
    const auto cost = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
      *g = a * x - b;
      return 0.5 * x.dot(a * x) - b.dot(x);
    };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    LbfgsParams p;
    p.mem_size = 16;
    // Near ||g|| ~ 1e-6 the decrease left is below the roundoff of f (~1e-16), where any
    // Armijo line search stalls; 1e-6 is the tightest gradient test that f's precision allows.
    p.g_epsilon = 1e-6;
    p.past = 0;
    const LbfgsResult r = lbfgs_minimize(p, cost, &x);
    EXPECT_EQ(r.status, LbfgsStatus::kConvergence) << lbfgs_strerror(r.status);
    EXPECT_LT((x - x_star).norm() / x_star.norm(), 1e-5);
  }
}

TEST(Lbfgs, RelativeDecreaseTestAndIterationCapStop) {
  Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1.0);
  LbfgsParams p;
  p.g_epsilon = 0.0;  // off, as GCOPTER runs it
  p.past = 3;
  p.delta = 1e-5;
  const LbfgsResult r = lbfgs_minimize(p, rosenbrock, &x);
  EXPECT_TRUE(r.status == LbfgsStatus::kStop || r.status == LbfgsStatus::kConvergence) << lbfgs_strerror(r.status);
  EXPECT_LT((x - Eigen::Vector2d(1.0, 1.0)).norm(), 1e-2);

  x = Eigen::Vector2d(-1.2, 1.0);
  p.max_iterations = 3;
  p.delta = 0.0;
  const LbfgsResult capped = lbfgs_minimize(p, rosenbrock, &x);
  EXPECT_EQ(capped.status, LbfgsStatus::kMaxIterations);
  EXPECT_EQ(capped.iterations, 3);
}

TEST(Lbfgs, CallbackCancels) {
  Eigen::VectorXd x = Eigen::Vector2d(-1.2, 1.0);
  const LbfgsResult r = lbfgs_minimize(
      LbfgsParams{}, rosenbrock, &x, [](const Eigen::VectorXd&, double, int k) { return k >= 2; });
  EXPECT_EQ(r.status, LbfgsStatus::kCanceled);
  EXPECT_EQ(r.iterations, 2);
}

TEST(Lbfgs, ErrorsAreReportedNotThrown) {
  Eigen::VectorXd x = Eigen::Vector2d(1.0, 2.0);
  LbfgsParams bad;
  bad.s_curv_coeff = 1e-5;  // below f_dec_coeff
  EXPECT_EQ(lbfgs_minimize(bad, rosenbrock, &x).status, LbfgsStatus::kInvalidParameters);
  const auto nan_cost = [](const Eigen::VectorXd&, Eigen::VectorXd* g) {
    g->setZero();
    return std::nan("");
  };
  EXPECT_EQ(lbfgs_minimize(LbfgsParams{}, nan_cost, &x).status, LbfgsStatus::kNonFiniteStart);
  // A cost that is NaN away from the start: the line search backs off and x stays finite.
  const auto cliff = [](const Eigen::VectorXd& v, Eigen::VectorXd* g) {
    if (v(0) > 1.5) {
      g->setConstant(std::nan(""));
      return std::nan("");
    }
    *g = Eigen::Vector2d(-1.0, 2.0 * v(1));
    return -v(0) + v(1) * v(1);
  };
  x = Eigen::Vector2d(0.0, 1.0);
  const LbfgsResult r = lbfgs_minimize(LbfgsParams{}, cliff, &x);
  EXPECT_TRUE(x.allFinite());
  EXPECT_LE(x(0), 1.5);
  (void)r;
  Eigen::VectorXd empty;
  EXPECT_THROW((void)lbfgs_minimize(LbfgsParams{}, rosenbrock, &empty), std::invalid_argument);
  for (int s = -7; s <= 3; ++s) EXPECT_GT(std::string(lbfgs_strerror(static_cast<LbfgsStatus>(s))).size(), 5u);
}

}  // namespace
}  // namespace ptnav
