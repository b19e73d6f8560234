#include "core/navigation/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ptnav {

ClearanceModel make_clearance_model(const Scenario& scenario, const std::vector<FootprintDisc>& mesh_discs) {
  ClearanceModel m;
  std::size_t mesh_i = 0;
  for (const Obstacle& o : scenario.obstacles) {
    if (const auto* b = std::get_if<BoxObstacle>(&o)) {
      m.rects.push_back({b->center.head<2>(), 0.5 * b->size.head<2>(), b->yaw});
    } else if (const auto* c = std::get_if<CylinderObstacle>(&o)) {
      m.discs.push_back({c->center, c->radius});
    } else {
      if (mesh_i < mesh_discs.size() && mesh_discs[mesh_i].radius > 0) m.discs.push_back(mesh_discs[mesh_i]);
      ++mesh_i;
    }
  }
  return m;
}

double clearance(const ClearanceModel& model, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : model.rects) {
    // p in the box frame, then the distance to the rectangle (0 inside)
    const Eigen::Vector2d d = p - r.center;
    const double c = std::cos(r.yaw), s = std::sin(r.yaw);
    const Eigen::Vector2d q(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const Eigen::Vector2d e = (q.cwiseAbs() - r.half).cwiseMax(0.0);
    best = std::min(best, e.norm());
  }
  for (const auto& disc : model.discs) best = std::min(best, std::max(0.0, (p - disc.center).norm() - disc.radius));
  return best;
}

}  // namespace ptnav
