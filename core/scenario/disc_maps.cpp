#include "core/scenario/disc_maps.hpp"

#include <random>
#include <string>

namespace ptnav {

Scenario disc_map(std::uint64_t seed) {
  Scenario s;
  s.name = "discs-" + std::to_string(seed);
  s.description = "random disc map (Section IX): 60 cylinders, r in [0.3, 1.0] m, seed " + std::to_string(seed);
  s.bounds.min = Eigen::Vector2d(0, 0);
  s.bounds.max = Eigen::Vector2d(20, 20);
  s.robot.start = Eigen::Vector3d(1, 1, 0);
  s.goals.push_back(Goal{Eigen::Vector2d(19, 19), std::nullopt});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 20.0), rad(0.3, 1.0);
  const Eigen::Vector2d start(1, 1), goal(19, 19);
  while (s.obstacles.size() < 60) {
    const Eigen::Vector2d c(pos(rng), pos(rng));
    const double r = rad(rng);
    // Keep start and goal themselves free.
    if ((c - start).norm() < r + 1.0 || (c - goal).norm() < r + 1.0) continue;
    s.obstacles.emplace_back(CylinderObstacle{c, r, 1.5});
  }
  return s;
}

}  // namespace ptnav
