#include "core/planning/nearest_reachable.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace ptnav {

std::optional<Eigen::Vector2d> nearest_reachable(const PlanningMap& map, const Eigen::Vector2d& start,
                                                 const Eigen::Vector2d& goal) {
  const double res = map.resolution();
  const Eigen::Vector2d lo = map.min_corner(), hi = map.max_corner();
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / res - 1e-9));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / res - 1e-9));
  const int si = static_cast<int>(std::floor((start.x() - lo.x()) / res));
  const int sj = static_cast<int>(std::floor((start.y() - lo.y()) / res));
  auto centre = [&](int i, int j) { return Eigen::Vector2d(lo + res * Eigen::Vector2d(i + 0.5, j + 0.5)); };
  if (si < 0 || sj < 0 || si >= nx || sj >= ny || map.in_collision(centre(si, sj))) return std::nullopt;
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  std::vector<int> stack{sj * nx + si};
  seen[static_cast<std::size_t>(sj * nx + si)] = 1;
  int best = sj * nx + si;
  double best_d = (centre(si, sj) - goal).squaredNorm();
  while (!stack.empty()) {
    const int c = stack.back();
    stack.pop_back();
    const int ci = c % nx, cj = c / nx;
    const double d = (centre(ci, cj) - goal).squaredNorm();
    if (d < best_d || (d == best_d && c < best)) {  // ties by index: the same cell whatever the walk order
      best_d = d;
      best = c;
    }
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int i = ci + di, j = cj + dj;
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        auto& s = seen[static_cast<std::size_t>(j * nx + i)];
        if (s) continue;
        s = 1;
        if (!map.in_collision(centre(i, j))) stack.push_back(j * nx + i);
      }
    }
  }
  return centre(best % nx, best / nx);
}

}  // namespace ptnav
