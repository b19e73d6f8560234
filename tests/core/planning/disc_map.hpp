#pragma once
// A tiny analytic PlanningMap for tests and benchmarks: disc obstacles (exact Euclidean
// distance, so the {s, v} pair has an exact gradient), a rectangular boundary, and terrain cost
// as a sum of Gaussian bumps clamped to [0, 1] (smooth gradient where unclamped).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

#include <Eigen/Core>

#include "core/planning/planning_map.hpp"
#include "core/planning/trajectory.hpp"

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
  double inflation_radius() const override { return inflation; }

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

// A constant-speed polyline trajectory through `points` (like a coarse search result).
inline Trajectory polyline(const std::vector<Eigen::Vector2d>& points, double speed) {
  Trajectory t;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d d = points[i + 1] - points[i];
    const double len = d.norm();
    if (len <= 0.0) continue;
    t.pieces.push_back(constant_acceleration_piece(points[i], d / len * speed, Eigen::Vector2d::Zero(), len / speed));
  }
  return t;
}

// A coarse collision-free polyline by Dijkstra on a 0.25 m grid (8-connected) at the map's
// inflation plus 0.1 m, then greedy line-of-sight shortcuts. Empty when no path exists.
inline std::vector<Eigen::Vector2d> grid_path(const DiscMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal) {
  const double res = 0.25, margin = 0.1;
  const int nx = static_cast<int>((map.hi.x() - map.lo.x()) / res) + 1;
  const int ny = static_cast<int>((map.hi.y() - map.lo.y()) / res) + 1;
  const auto cell_pos = [&](int i, int j) { return Eigen::Vector2d(map.lo.x() + i * res, map.lo.y() + j * res); };
  const auto free_at = [&](const Eigen::Vector2d& p) {
    if (map.in_collision(p)) return false;
    return map.clearance(p) > map.inflation + margin;
  };
  const auto index = [&](int i, int j) { return j * nx + i; };
  const int si = static_cast<int>(std::lround((start.x() - map.lo.x()) / res));
  const int sj = static_cast<int>(std::lround((start.y() - map.lo.y()) / res));
  const int gi = static_cast<int>(std::lround((goal.x() - map.lo.x()) / res));
  const int gj = static_cast<int>(std::lround((goal.y() - map.lo.y()) / res));
  std::vector<double> dist(static_cast<std::size_t>(nx * ny), 1e300);
  std::vector<int> parent(static_cast<std::size_t>(nx * ny), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(index(si, sj))] = 0.0;
  open.push({0.0, index(si, sj)});
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(k)]) continue;
    if (k == index(gi, gj)) break;
    const int i = k % nx, j = k / nx;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const int a = i + di, b = j + dj;
        if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny || !free_at(cell_pos(a, b))) continue;
        const double nd = d + res * std::hypot(di, dj);
        if (nd < dist[static_cast<std::size_t>(index(a, b))]) {
          dist[static_cast<std::size_t>(index(a, b))] = nd;
          parent[static_cast<std::size_t>(index(a, b))] = k;
          open.push({nd, index(a, b)});
        }
      }
    }
  }
  if (parent[static_cast<std::size_t>(index(gi, gj))] < 0) return {};
  std::vector<Eigen::Vector2d> cells;
  for (int k = index(gi, gj); k >= 0; k = parent[static_cast<std::size_t>(k)]) cells.push_back(cell_pos(k % nx, k / nx));
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  cells.back() = goal;
  const auto visible = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05)) + 1;
    for (int s = 0; s <= n; ++s)
      if (!free_at(a + (b - a) * s / n)) return false;
    return true;
  };
  std::vector<Eigen::Vector2d> out{cells.front()};
  std::size_t at = 0;
  while (at + 1 < cells.size()) {
    std::size_t next = at + 1;
    for (std::size_t k = cells.size() - 1; k > at + 1; --k)
      if (visible(cells[at], cells[k])) {
        next = k;
        break;
      }
    out.push_back(cells[next]);
    at = next;
  }
  return out;
}

}  // namespace ptnav::testing
