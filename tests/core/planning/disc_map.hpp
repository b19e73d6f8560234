#pragma once
// A tiny analytic PlanningMap for tests and benchmarks: disc obstacles (exact Euclidean
// distance, so the {s, v} pair has an exact gradient), a rectangular boundary, and terrain cost
// as a sum of Gaussian bumps clamped to [0, 1] (smooth gradient where unclamped).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "core/planning/planning_map.hpp"

namespace ptnav::testing {

struct Disc {
  Eigen::Vector2d center{0.0, 0.0};  // [m]
  double radius{0.5};                // [m]
};

struct Bump {
  Eigen::Vector2d center{0.0, 0.0};  // [m]
  double sigma{1.0};                 // [m]
  double height{1.0};                // peak terrain cost
};

class DiscMap final : public PlanningMap {
 public:
  std::vector<Disc> discs;
  std::vector<Bump> bumps;
  Eigen::Vector2d lo{-5.0, -5.0}, hi{25.0, 25.0};
  double inflation{0.3};   // robot radius + safety margin used by in_collision [m]
  double max_range{5.0};   // clearance cap [m]

  Eigen::Vector2d min_corner() const override { return lo; }
  Eigen::Vector2d max_corner() const override { return hi; }
  double resolution() const override { return 0.1; }

  bool in_collision(const Eigen::Vector2d& p) const override {
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) return true;
    for (const Disc& d : discs)
      if ((p - d.center).norm() < d.radius + inflation) return true;
    return false;
  }
  double clearance(const Eigen::Vector2d& p) const override {
    double best = max_range;
    for (const Disc& d : discs) best = std::min(best, (p - d.center).norm() - d.radius);
    return best;
  }
  bool nearest_obstacle(const Eigen::Vector2d& p, double range, ObstaclePair* pair) const override {
    double best = std::numeric_limits<double>::infinity();
    for (const Disc& d : discs) {
      const Eigen::Vector2d r = p - d.center;
      const double n = r.norm();
      const double dist = n - d.radius;
      if (dist < best) {
        best = dist;
        pair->direction = n > 0.0 ? Eigen::Vector2d(r / n) : Eigen::Vector2d(1.0, 0.0);
        pair->surface = d.center + d.radius * pair->direction;
        pair->distance = dist;
      }
    }
    return best <= range;
  }
  double terrain_cost(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const override {
    double h = 0.0;
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (const Bump& b : bumps) {
      const Eigen::Vector2d r = p - b.center;
      const double e = b.height * std::exp(-0.5 * r.squaredNorm() / (b.sigma * b.sigma));
      h += e;
      g -= e / (b.sigma * b.sigma) * r;
    }
    if (h > 1.0) {
      h = 1.0;
      g.setZero();
    }
    if (gradient != nullptr) *gradient = g;
    return h;
  }
  double obstacle_density(const Eigen::Vector2d& p, double d_s) const override {
    int in = 0, all = 0;
    for (int i = -4; i <= 4; ++i) {
      for (int j = -4; j <= 4; ++j) {
        const Eigen::Vector2d o(i * d_s / 4.0, j * d_s / 4.0);
        if (o.norm() > d_s) continue;
        ++all;
        for (const Disc& d : discs)
          if ((p + o - d.center).norm() < d.radius) {
            ++in;
            break;
          }
      }
    }
    return all > 0 ? static_cast<double>(in) / all : 0.0;
  }
};

}  // namespace ptnav::testing
