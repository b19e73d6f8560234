#pragma once
// The 8-connected walk over a planning map's cells that grid_reachable (planner.hpp) and
// nearest_reachable (nearest_reachable.hpp) share: cells of side map.resolution() from
// map.min_corner(), each visited once.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/planning/planning_map.hpp"

namespace ptnav {

struct GridCells {
  explicit GridCells(const PlanningMap& map)
      : lo(map.min_corner()), res(map.resolution()),
        nx(static_cast<int>(std::ceil((map.max_corner().x() - lo.x()) / res - 1e-9))),
        ny(static_cast<int>(std::ceil((map.max_corner().y() - lo.y()) / res - 1e-9))) {}
  Eigen::Vector2d lo;
  double res;
  int nx, ny;
  Eigen::Vector2d centre(int i, int j) const { return lo + res * Eigen::Vector2d(i + 0.5, j + 0.5); }
  // The cell holding p, unclamped (may lie outside).
  Eigen::Vector2i cell(const Eigen::Vector2d& p) const {
    return {static_cast<int>(std::floor((p.x() - lo.x()) / res)), static_cast<int>(std::floor((p.y() - lo.y()) / res))};
  }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
};

// From cell (si, sj) (inside), visit(i, j) for it and every cell reached through 8-neighbours for
// which enter(i, j) holds, each once; the walk stops as soon as visit returns false.
template <class Enter, class Visit>
void flood_cells(const GridCells& g, int si, int sj, Enter enter, Visit visit) {
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(g.nx) * static_cast<std::size_t>(g.ny), 0);
  std::vector<Eigen::Vector2i> stack{{si, sj}};
  seen[static_cast<std::size_t>(sj * g.nx + si)] = 1;
  while (!stack.empty()) {
    const Eigen::Vector2i c = stack.back();
    stack.pop_back();
    if (!visit(c.x(), c.y())) return;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int i = c.x() + di, j = c.y() + dj;
        if (!g.inside(i, j)) continue;
        auto& s = seen[static_cast<std::size_t>(j * g.nx + i)];
        if (s) continue;
        s = 1;
        if (enter(i, j)) stack.emplace_back(i, j);
      }
    }
  }
}

}  // namespace ptnav
