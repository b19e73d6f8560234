#include "core/navigation/start_state.hpp"

#include <algorithm>
#include <cmath>

namespace ptnav {

bool nearest_free(const PlanningMap& map, const Eigen::Vector2d& p, double max_r, Eigen::Vector2d* out) {
  const double res = map.resolution();
  for (double rad = res; rad <= max_r + 1e-9; rad += res) {
    const int n = std::max(8, static_cast<int>(2 * M_PI * rad / res));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d c = p + rad * Eigen::Vector2d(std::cos(2 * M_PI * k / n), std::sin(2 * M_PI * k / n));
      if (!map.in_collision(c)) {
        *out = c;
        return true;
      }
    }
  }
  return false;
}

PlanStart plan_start_state(const PlanningMap& map, const Eigen::Vector2d& p_W, const Eigen::Vector2d& v_W,
                           double latency_s, double v_max, double free_search_radius) {
  PlanStart s;
  // The state predicted at t + L, at most at v_max.
  Eigen::Vector2d v0 = v_W;
  if (v0.norm() > v_max) v0 *= v_max / v0.norm();
  Eigen::Vector2d p0 = p_W + latency_s * v0;
  // In the inflated zone: the robot's own position, else the nearest free point, at rest.
  if (map.in_collision(p0)) p0 = p_W;
  if (map.in_collision(p0)) {
    if (!nearest_free(map, p0, free_search_radius, &p0)) s.status = PlanStartStatus::kNoFreePoint;
    v0.setZero();
  }
  s.position = p0;
  s.velocity = v0;
  return s;
}

}  // namespace ptnav
