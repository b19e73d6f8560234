#include "core/planning/obvp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ptnav {
namespace {

// Largest real root of m³ + a·m² + b·m + c = 0 (Cardano / trigonometric form), Newton-polished.
double largest_cubic_root(double a, double b, double c) {
  const double q = (a * a - 3.0 * b) / 9.0;
  const double r = (2.0 * a * a * a - 9.0 * a * b + 27.0 * c) / 54.0;
  double x = 0.0;
  if (r * r < q * q * q) {
    const double theta = std::acos(std::clamp(r / std::sqrt(q * q * q), -1.0, 1.0));
    x = -2.0 * std::sqrt(q) * std::cos(theta / 3.0) - a / 3.0;  // the largest of the three
    x = std::max({x, -2.0 * std::sqrt(q) * std::cos((theta + 2.0 * std::numbers::pi) / 3.0) - a / 3.0,
                  -2.0 * std::sqrt(q) * std::cos((theta - 2.0 * std::numbers::pi) / 3.0) - a / 3.0});
  } else {
    const double s = -std::copysign(std::cbrt(std::abs(r) + std::sqrt(r * r - q * q * q)), r);
    const double t = (s != 0.0) ? q / s : 0.0;
    x = s + t - a / 3.0;
  }
  for (int it = 0; it < 3; ++it) {
    const double f = ((x + a) * x + b) * x + c;
    const double df = (3.0 * x + 2.0 * a) * x + b;
    if (df == 0.0) break;
    x -= f / df;
  }
  return x;
}

int solve_quadratic(double b, double c, double* out) {  // x² + b x + c = 0
  const double disc = b * b - 4.0 * c;
  if (disc < 0.0) return 0;
  const double s = std::sqrt(disc);
  out[0] = 0.5 * (-b - s);
  out[1] = 0.5 * (-b + s);
  return 2;
}

}  // namespace

int solve_depressed_quartic(double p, double q, double r, double roots[4]) {
  int n = 0;
  double tmp[2];
  if (std::abs(q) < 1e-14 * std::max({1.0, std::abs(p), std::abs(r)})) {
    // Biquadratic: y = x², y² + p y + r = 0.
    const int k = solve_quadratic(p, r, tmp);
    for (int i = 0; i < k; ++i) {
      if (tmp[i] >= 0.0) {
        roots[n++] = std::sqrt(tmp[i]);
        roots[n++] = -std::sqrt(tmp[i]);
      }
    }
  } else {
    // Ferrari: 8m³ + 8p m² + (2p² − 8r) m − q² = 0 has a root m > 0.
    const double m = largest_cubic_root(p, 0.25 * p * p - r, -0.125 * q * q);
    if (!(m > 0.0)) return 0;
    const double s = std::sqrt(2.0 * m);
    const double e = q / (2.0 * s);
    int k = solve_quadratic(-s, 0.5 * p + m + e, tmp);
    for (int i = 0; i < k; ++i) roots[n++] = tmp[i];
    k = solve_quadratic(s, 0.5 * p + m - e, tmp);
    for (int i = 0; i < k; ++i) roots[n++] = tmp[i];
  }
  // Newton polish against the original quartic.
  for (int i = 0; i < n; ++i) {
    double x = roots[i];
    for (int it = 0; it < 2; ++it) {
      const double f = ((x * x + p) * x + q) * x + r;
      const double df = (4.0 * x * x + 2.0 * p) * x + q;
      if (df == 0.0) break;
      x -= f / df;
    }
    roots[i] = x;
  }
  return n;
}

double obvp_energy(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                   const Eigen::Vector2d& v1, double T) {
  const Eigen::Vector2d d = p1 - p0 - v0 * T;
  const Eigen::Vector2d dv = v1 - v0;
  return 12.0 * d.squaredNorm() / (T * T * T) - 12.0 * d.dot(dv) / (T * T) + 4.0 * dv.squaredNorm() / T;
}

double obvp_cost(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                 const Eigen::Vector2d& v1, double T, double w_t, double w_e) {
  return w_t * T + w_e * obvp_energy(p0, v0, p1, v1, T);
}

ObvpSolution obvp_optimal(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                          const Eigen::Vector2d& v1, double w_t, double w_e, double t_min) {
  const Eigen::Vector2d dp = p1 - p0;
  const double c1 = 4.0 * (v0.squaredNorm() + v0.dot(v1) + v1.squaredNorm());
  const double c2 = -12.0 * (v0 + v1).dot(dp);
  const double c3 = 12.0 * dp.squaredNorm();
  // w_t T⁴ − w_e c1 T² − 2 w_e c2 T − 3 w_e c3 = 0, divided by w_t.
  const double k = w_e / w_t;
  double roots[4];
  const int n = solve_depressed_quartic(-k * c1, -2.0 * k * c2, -3.0 * k * c3, roots);
  ObvpSolution best{0.0, std::numeric_limits<double>::infinity()};
  auto consider = [&](double T) {
    if (!(T > 0.0) || !std::isfinite(T)) return;
    const double c = obvp_cost(p0, v0, p1, v1, T, w_t, w_e);
    if (c < best.cost) best = {T, c};
  };
  for (int i = 0; i < n; ++i) {
    if (roots[i] >= t_min) consider(roots[i]);
  }
  if (t_min > 0.0) consider(t_min);
  if (!std::isfinite(best.cost)) {
    // Identical states with t_min = 0: nothing to do; report a vanishing duration.
    best = {0.0, 0.0};
  }
  return best;
}

PolyPiece obvp_piece(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0, const Eigen::Vector2d& p1,
                     const Eigen::Vector2d& v1, double T) {
  const Eigen::Vector2d d = p1 - p0 - v0 * T;
  const Eigen::Vector2d dv = v1 - v0;
  const Eigen::Vector2d alpha = -12.0 / (T * T * T) * d + 6.0 / (T * T) * dv;  // jerk
  const Eigen::Vector2d beta = 6.0 / (T * T) * d - 2.0 / T * dv;                // initial acceleration
  PolyPiece piece;
  piece.duration = T;
  piece.coeffs.col(0) = p0;
  piece.coeffs.col(1) = v0;
  piece.coeffs.col(2) = 0.5 * beta;
  piece.coeffs.col(3) = alpha / 6.0;
  return piece;
}

}  // namespace ptnav
