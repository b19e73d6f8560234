#pragma once
// Shared by the narrow-terrain and target-rule tests: an elevation map with a raised plank.
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "core/mapping/elevation_map.hpp"

namespace ptnav::testing {

// An elevation map over the box [lo, hi], known everywhere: floor at 0, and a plank top at 0.3 m
// where x lies in [x0, x1] and |y| < half_width (a surface narrow in itself, CorridorSample::surface).
inline ElevationMap plank_elevation(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double x0, double x1,
                                    double half_width) {
  ElevationMap e(lo, hi, MappingParams{});
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < e.nx(); ++i)
    for (int j = 0; j < e.ny(); ++j) {
      const Eigen::Vector2d c = e.center(i, j);
      const bool plank = c.x() >= x0 && c.x() <= x1 && std::abs(c.y()) < half_width;
      pts.emplace_back(c.x(), c.y(), plank ? 0.3 : 0.0);
    }
  (void)e.insert_point_cloud(pts);
  return e;
}

}  // namespace ptnav::testing
