#include "core/planning/trajectory.hpp"

#include <algorithm>

namespace ptnav {

double Trajectory::duration() const {
  double d = 0.0;
  for (const PolyPiece& p : pieces) d += p.duration;
  return d;
}

Eigen::Vector2d Trajectory::eval(double t, int order) const {
  if (pieces.empty()) return Eigen::Vector2d::Zero();
  t = std::max(t, 0.0);
  std::size_t i = 0;
  while (i + 1 < pieces.size() && t > pieces[i].duration) {
    t -= pieces[i].duration;
    ++i;
  }
  const PolyPiece& piece = pieces[i];
  return piece.eval(std::min(t, piece.duration), order);
}

Eigen::Vector2d PolyPiece::eval(double s, int order) const {
  // Horner on the differentiated coefficients.
  Eigen::Vector2d value = Eigen::Vector2d::Zero();
  for (int k = 5; k >= order; --k) {
    double factor = 1.0;
    for (int j = 0; j < order; ++j) factor *= static_cast<double>(k - j);
    value = value * s + factor * coeffs.col(k);
  }
  return value;
}

std::vector<Eigen::Vector2d> Trajectory::junctions() const {
  std::vector<Eigen::Vector2d> out;
  if (pieces.empty()) return out;
  double t = 0.0;
  out.push_back(eval(0.0));
  for (const PolyPiece& p : pieces) {
    t += p.duration;
    out.push_back(eval(t));
  }
  return out;
}

double Trajectory::length(double dt) const {
  const double total = duration();
  double len = 0.0;
  Eigen::Vector2d prev = eval(0.0);
  for (double t = dt; t < total + dt; t += dt) {
    const Eigen::Vector2d p = eval(std::min(t, total));
    len += (p - prev).norm();
    prev = p;
  }
  return len;
}

PolyPiece constant_acceleration_piece(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0,
                                      const Eigen::Vector2d& a, double tau) {
  PolyPiece piece;
  piece.duration = tau;
  piece.coeffs.col(0) = p0;
  piece.coeffs.col(1) = v0;
  piece.coeffs.col(2) = 0.5 * a;
  return piece;
}

}  // namespace ptnav
