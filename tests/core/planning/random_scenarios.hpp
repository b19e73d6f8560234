#pragma once
// Seeded random cluttered 20 m x 20 m scenarios for the planner tests and benchmark, an exact
// point-to-geometry distance, and an independent path-existence check (flood fill on a fine grid).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace ptnav::testing {

// Exact planar distance from p to the obstacle's footprint (negative inside) [m].
inline double footprint_distance(const Obstacle& obstacle, const Eigen::Vector2d& p) {
  if (const auto* c = std::get_if<CylinderObstacle>(&obstacle)) return (p - c->center).norm() - c->radius;
  if (const auto* b = std::get_if<BoxObstacle>(&obstacle)) {
    const double co = std::cos(b->yaw), si = std::sin(b->yaw);
    const Eigen::Vector2d rel = p - b->center.head<2>();
    const Eigen::Vector2d q(std::abs(co * rel.x() + si * rel.y()) - 0.5 * b->size.x(),
                            std::abs(-si * rel.x() + co * rel.y()) - 0.5 * b->size.y());
    const Eigen::Vector2d out = q.cwiseMax(0.0);
    return out.norm() + std::min(std::max(q.x(), q.y()), 0.0);
  }
  return 1e9;  // meshes are not generated here
}

inline double min_footprint_distance(const Scenario& s, const Eigen::Vector2d& p) {
  double d = 1e9;
  for (const Obstacle& o : s.obstacles) d = std::min(d, footprint_distance(o, p));
  return d;
}

// Options of the generator.
struct RandomMapSpec {
  int boxes{20};              // boxes, 0.4–1.6 m sides, any yaw, 1 m tall
  int cylinders{20};          // cylinders, radius 0.3–1.0 m (core/DESIGN.md D17), 1.5 m tall
  double keep_out{1.5};       // no obstacle within this distance of start and goal [m]
};

// A 20 x 20 m scenario [0, 20]², start (1, 1), goal (19, 19), obstacles drawn from `seed`.
inline Scenario random_scenario(std::uint64_t seed, const RandomMapSpec& spec = {}) {
  Scenario s;
  s.name = "random-" + std::to_string(seed);
  s.bounds.min = Eigen::Vector2d(0.0, 0.0);
  s.bounds.max = Eigen::Vector2d(20.0, 20.0);
  s.robot.start = Eigen::Vector3d(1.0, 1.0, 0.0);
  s.goals.push_back(Goal{Eigen::Vector2d(19.0, 19.0), std::nullopt});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 20.0), unit(0.0, 1.0);
  const Eigen::Vector2d start(1.0, 1.0), goal(19.0, 19.0);
  auto far_enough = [&](const Obstacle& o) {
    return footprint_distance(o, start) > spec.keep_out && footprint_distance(o, goal) > spec.keep_out;
  };
  int boxes = 0, cylinders = 0;
  while (boxes < spec.boxes || cylinders < spec.cylinders) {
    if (boxes < spec.boxes && (cylinders >= spec.cylinders || unit(rng) < 0.5)) {
      BoxObstacle b;
      b.center = Eigen::Vector3d(pos(rng), pos(rng), 0.5);
      b.size = Eigen::Vector3d(0.4 + 1.2 * unit(rng), 0.4 + 1.2 * unit(rng), 1.0);
      b.yaw = 3.14159265358979 * unit(rng);
      if (!far_enough(Obstacle(b))) continue;
      s.obstacles.emplace_back(b);
      ++boxes;
    } else {
      CylinderObstacle c;
      c.center = Eigen::Vector2d(pos(rng), pos(rng));
      c.radius = 0.3 + 0.7 * unit(rng);
      c.height = 1.5;
      if (!far_enough(Obstacle(c))) continue;
      s.obstacles.emplace_back(c);
      ++cylinders;
    }
  }
  return s;
}

// True when a 4-connected chain of grid points (spacing `step`) with exact clearance >= `radius`
// joins the start and the goal: the independent existence check.
inline bool path_exists(const Scenario& s, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double radius,
                        double step = 0.05) {
  const Eigen::Vector2d lo = s.bounds.min, hi = s.bounds.max;
  const int nx = static_cast<int>((hi.x() - lo.x()) / step), ny = static_cast<int>((hi.y() - lo.y()) / step);
  auto idx = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2i(std::clamp(static_cast<int>((p.x() - lo.x()) / step), 0, nx - 1),
                           std::clamp(static_cast<int>((p.y() - lo.y()) / step), 0, ny - 1));
  };
  // Blocked cells: rasterise each obstacle's footprint grown by `radius` (exact distance test).
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(nx * ny), 0);
  for (const Obstacle& o : s.obstacles) {
    double reach = 0.0;
    Eigen::Vector2d c(0, 0);
    if (const auto* cy = std::get_if<CylinderObstacle>(&o)) {
      c = cy->center;
      reach = cy->radius;
    } else if (const auto* bx = std::get_if<BoxObstacle>(&o)) {
      c = bx->center.head<2>();
      reach = 0.5 * bx->size.head<2>().norm();
    } else {
      continue;
    }
    const Eigen::Vector2i i0 = idx(c - Eigen::Vector2d::Constant(reach + radius));
    const Eigen::Vector2i i1 = idx(c + Eigen::Vector2d::Constant(reach + radius));
    for (int j = i0.y(); j <= i1.y(); ++j) {
      for (int i = i0.x(); i <= i1.x(); ++i) {
        const Eigen::Vector2d p = lo + step * Eigen::Vector2d(i + 0.5, j + 0.5);
        if (footprint_distance(o, p) < radius) blocked[static_cast<std::size_t>(j * nx + i)] = 1;
      }
    }
  }
  std::vector<std::uint8_t> state(static_cast<std::size_t>(nx * ny), 0);  // 2 = visited
  auto free = [&](int i, int j) { return blocked[static_cast<std::size_t>(j * nx + i)] == 0; };
  const Eigen::Vector2i sa = idx(a), sb = idx(b);
  if (!free(sa.x(), sa.y()) || !free(sb.x(), sb.y())) return false;
  std::vector<Eigen::Vector2i> stack{sa};
  state[static_cast<std::size_t>(sa.y() * nx + sa.x())] = 2;
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    if (c == sb) return true;
    const Eigen::Vector2i nb[4] = {{c.x() + 1, c.y()}, {c.x() - 1, c.y()}, {c.x(), c.y() + 1}, {c.x(), c.y() - 1}};
    for (const Eigen::Vector2i& q : nb) {
      if (q.x() < 0 || q.y() < 0 || q.x() >= nx || q.y() >= ny) continue;
      auto& st = state[static_cast<std::size_t>(q.y() * nx + q.x())];
      if (st == 2) continue;
      st = 2;
      if (free(q.x(), q.y())) stack.push_back(q);
    }
  }
  return false;
}

}  // namespace ptnav::testing
