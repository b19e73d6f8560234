#include "core/mapping/terrain_snapshot.hpp"

#include <cstddef>

#include "core/mapping/elevation_map.hpp"

namespace ptnav {

TerrainSnapshot snapshot_terrain(const ElevationMap& map) {
  TerrainSnapshot s;
  s.origin_W = map.origin();
  s.resolution = map.resolution();
  s.nx = map.nx();
  s.ny = map.ny();
  const auto n = static_cast<std::size_t>(s.nx) * static_cast<std::size_t>(s.ny);
  s.ground.resize(n);
  s.cost.resize(n);
  s.traversable.resize(n);
  for (int j = 0; j < s.ny; ++j) {
    for (int i = 0; i < s.nx; ++i) {
      const auto k = static_cast<std::size_t>(map.index(i, j));
      s.ground[k] = static_cast<float>(map.ground(i, j));
      s.cost[k] = static_cast<float>(map.terrain_cost(i, j));
      s.traversable[k] = map.traversable(i, j) ? 1 : 0;
    }
  }
  return s;
}

}  // namespace ptnav
