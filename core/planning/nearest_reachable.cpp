#include "core/planning/nearest_reachable.hpp"

#include "core/planning/grid_flood.hpp"

namespace ptnav {

std::optional<Eigen::Vector2d> nearest_reachable(const PlanningMap& map, const Eigen::Vector2d& start,
                                                 const Eigen::Vector2d& goal) {
  const GridCells g(map);
  const Eigen::Vector2i s = g.cell(start);
  if (!g.inside(s.x(), s.y()) || map.in_collision(g.centre(s.x(), s.y()))) return std::nullopt;
  Eigen::Vector2i best = s;
  double best_d = (g.centre(s.x(), s.y()) - goal).squaredNorm();
  auto index = [&](const Eigen::Vector2i& c) { return c.y() * g.nx + c.x(); };
  flood_cells(
      g, s.x(), s.y(), [&](int i, int j) { return !map.in_collision(g.centre(i, j)); },
      [&](int i, int j) {
        const Eigen::Vector2i c(i, j);
        const double d = (g.centre(i, j) - goal).squaredNorm();
        if (d < best_d || (d == best_d && index(c) < index(best))) {  // ties by index: whatever the walk order
          best_d = d;
          best = c;
        }
        return true;
      });
  return g.centre(best.x(), best.y());
}

}  // namespace ptnav
